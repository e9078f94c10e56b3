# From a finished report to tables, statistics, figures and comparisons with
# published tables. Reads reports; never runs anything (no arrow to harness/).
mh_room(mh_analysis)
target_link_libraries(mh_analysis PUBLIC mh_study mh_io Boost::headers)
