// DIR/report.html of a UAV study (uav-scenario or uav-pursuit): the study
// settings (uav_study.json), its outcome tables (tables.md or pursuit.md: the
// Table 8/9 layout, the outcomes per algorithm, the comparison with the paper)
// and its maps and figures (DIR/figures: the top views, mean paths, 3-D view,
// altitude cut-aways, terrain profiles, pursuit views) inlined as SVG (a
// figure with only a PNG as a data: URI). One self-contained page: no
// network, no script, no external file. Written when a UAV study completes
// and by `mhbench report DIR` on a UAV folder.
#pragma once

#include <filesystem>

namespace mh::uav {

// Reads DIR/uav_study.json, the Markdown tables and DIR/figures; writes
// DIR/report.html atomically and returns its path. Throws naming the file
// when uav_study.json is missing or malformed.
std::filesystem::path write_uav_html_report(const std::filesystem::path& dir);

// DIR holds a UAV study's outputs (uav_study.json and no report.json).
bool is_uav_output_dir(const std::filesystem::path& dir);

}  // namespace mh::uav
