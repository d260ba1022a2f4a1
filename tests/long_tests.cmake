# The integration tests that drive whole scenarios for minutes of simulated time: label "long" (besides
# "integration"). They check behaviour, which a sanitized build does not change; `scripts/setup.sh sanitize`
# leaves them out (ctest -LE long), where each takes 30 s to 9 minutes. Included by ctest after the tests
# are discovered (TEST_INCLUDE_FILES in tests/CMakeLists.txt).
set(pfdrive_long_tests
  PfLoop.NmpcTracksThePlanBetterThanFeedForwardUnderPlantMismatch
  PfLoop.TrafficJamMovesOnWithoutCollision
  PfLoop.OvertakesTheStandstillOvAndReturnsToTheInnerLane
  PaperSequences.Fig3OvertakingTheStandstillOv
  PaperSequences.Fig4TrafficJamFollowsChangesLaneOvertakesAndReturns
  Scenarios.ThreeLanesOvertakesOnTheLeftThenOnTheRight
  Scenarios.DenseTrafficWithSumoLaneChangesIsSafeAndKeepsMoving
  Scenarios.StopAndGoWaveStopsTheEgoAndItDrivesOffAgain
  Scenarios.CutInCloseAheadIsAbsorbedWithoutCollision
  Sweep.SmallSliceRunsAndReportsPerPlanner
  Plot.RunOfThePfPlannerGivesReadablePngs
  OpenRoutes.EveryBaselineArrivesWithoutCollisionOrDeparture)
set_tests_properties(${pfdrive_long_tests} PROPERTIES LABELS "integration;long")
