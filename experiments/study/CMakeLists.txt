# What a study is: the study file read and validated, its tasks, their seeds.
mh_room(mh_study)
target_link_libraries(mh_study PUBLIC mh_suites mh_io)
