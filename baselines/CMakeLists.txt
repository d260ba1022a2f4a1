# OMPL baselines behind planner::Planner (OMPL is included nowhere else).
add_library(pfdrive_baselines ompl_common.cpp ompl_control.cpp ompl_rrtstar.cpp ompl_planners.cpp)
target_include_directories(pfdrive_baselines PUBLIC ${PFDRIVE_SOURCE_ROOT})
target_link_libraries(pfdrive_baselines PUBLIC pfdrive_core pfdrive_planner PRIVATE pfdrive_ompl_dep)
target_compile_options(pfdrive_baselines PRIVATE -Wall -Wextra)
