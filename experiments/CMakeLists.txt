# experiments/ is six rooms, each an OBJECT library whose links name the rooms
# it uses (the arrows of docs/architecture.md); all of them go into the one
# mhbench library. Study files live in studies/.
add_subdirectory(io)
add_subdirectory(suites)
add_subdirectory(study)
add_subdirectory(analysis)
add_subdirectory(harness)
add_subdirectory(uav)
