// myopt_study STUDY.json OUT_DIR: runs a study file (which may name MyOpt
// beside any registered optimizer) with mhbench's harness, resumably, and
// writes the report, tables, statistics and figures into OUT_DIR.
#include <cstdio>
#include <exception>

#include "experiments/analysis/report_outputs.hpp"
#include "experiments/harness/runner.hpp"
#include "experiments/study/study.hpp"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s STUDY.json OUT_DIR\n", argv[0]);
        return 2;
    }
    try {
        const mh::Study study = mh::load_study(argv[1]);
        const mh::RunSummary s = mh::run_study(study, argv[2], mh::RunOptions{});
        std::printf("%s: %zu runs selected, %zu already done, %zu run now\n", study.name.c_str(), s.selected,
                    s.skipped, s.ran);
        if (s.report_written) mh::analysis::write_report_outputs(argv[2], mh::analysis::ReportOptions{});
        return s.report_written ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "myopt_study: error: %s\n", e.what());
        return 1;
    }
}
