# The CEC 2022 competition: the per-run result files, the organizers' scoring
# and the leaderboard with its outputs, figures and fidelity tables. Analysis:
# reads files, runs nothing (no arrow to harness/). The protocol facts the
# study needs (budgets, recording points, seeds) are in study/.
mh_room(mh_competition)
target_link_libraries(mh_competition PUBLIC mh_analysis mh_study mh_io)
