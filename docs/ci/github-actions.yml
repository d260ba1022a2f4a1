# pfdrive in GitHub Actions: a headless bench of every scenario, shortened, on Debian 12, published as a
# JUnit test report, a job summary and artifacts. Copy to .github/workflows/bench.yml.
#
# The job fails with the bench's exit code: 1 when a run missed its expectations or a scenario x planner's
# mean score is below --min-score, 3 when a run crashed or could not run (README: "CI").
#
# The bench: the PF planner on every scenario, seeds 1 and 2, 80 s each (three_lane's fourth lane change,
# which its expectations ask for, comes at 75 s); lanekeep is left out, it never overtakes and so always
# misses three_lane's min_lane_changes. --min-score 0.7: the lowest mean today is stop_and_go's 0.75.
name: bench

on:
  push:
  pull_request:
  workflow_dispatch:

jobs:
  bench:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 45
    permissions:
      contents: read
      checks: write  # the test report's check run
    steps:
      - name: git for the checkout
        run: apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends git ca-certificates

      - uses: actions/checkout@v4

      - name: Install and build (README, "Set-up")
        run: scripts/setup.sh build

      - name: Headless bench, every scenario shortened to 80 s
        run: >-
          build/pfdrive bench scenarios/*.yaml --planners pf --seeds 1-2 --duration 80 --jobs 2
          --out ci-bench --junit ci-bench/junit.xml --min-score 0.7

      - name: Plots of the bench
        if: ${{ !cancelled() }}
        run: build/pfdrive plot ci-bench

      - name: Test report (JUnit)
        if: ${{ !cancelled() }}
        uses: mikepenz/action-junit-report@v5
        with:
          report_paths: ci-bench/junit.xml
          check_name: pfdrive bench
          include_passed: true
          detailed_summary: true
          require_tests: true

      - name: Bench summary on the run's page
        if: ${{ !cancelled() }}
        run: cat ci-bench/summary.md >> "$GITHUB_STEP_SUMMARY"

      - name: Artifacts
        if: ${{ !cancelled() }}
        uses: actions/upload-artifact@v4
        with:
          name: ci-bench
          path: |
            ci-bench/junit.xml
            ci-bench/summary.md
            ci-bench/results.csv
            ci-bench/plots/
            ci-bench/runs/*/metrics.json
            ci-bench/runs/*/stderr.txt
          if-no-files-found: warn
