// DIR/report.html: the study in one self-contained page for the browser. The
// settings, the mean and std tables of every dimension with the best marked,
// the Wilcoxon and Friedman statistics, every figure (the SVGs of DIR/figures
// inlined), and the comparisons with published tables (and the placements)
// the folder holds. No network, no script, no external file: it opens from a
// copied folder, a mail attachment, or a CI artefact.
#pragma once

#include <filesystem>

#include "experiments/analysis/report_reader.hpp"
#include "experiments/analysis/study_statistics.hpp"

namespace mh::analysis {

// Reads the figures and comparison files already written under `dir`;
// writes dir/report.html atomically and returns its path.
std::filesystem::path write_html_report(const std::filesystem::path& dir, const Report& report,
                                        const StudyStatistics& stats, int digits);

// The pieces, shared with the UAV study's page (experiments/uav/uav_html_report.hpp):
// the page's start (doctype, title, the inline style sheet, <body>), a figure
// inlined from FIGURE_DIR/STEM.svg (else STEM.png as a data: URI) with its
// caption, and the Markdown mhbench writes (headings, pipe tables, paragraphs;
// `code`, **bold**, *italic*) as HTML.
std::string html_page_start(const std::string& title);
std::string html_figure(const std::filesystem::path& figure_dir, const std::string& stem);
std::string markdown_to_html(const std::string& markdown);

}  // namespace mh::analysis
