# pfdrive in GitLab CI: a headless bench of every scenario, shortened, on Debian 12, published as a JUnit
# test report (merge request widget, pipeline "Tests" tab) and artifacts. Copy the job into .gitlab-ci.yml,
# or `include: {local: docs/ci/gitlab-ci.yml}`.
#
# The job fails with the bench's exit code: 1 when a run missed its expectations or a scenario x planner's
# mean score is below --min-score, 3 when a run crashed or could not run (README: "CI").
#
# The bench: the PF planner on every scenario, seeds 1 and 2, 80 s each (three_lane's fourth lane change,
# which its expectations ask for, comes at 75 s); lanekeep is left out, it never overtakes and so always
# misses three_lane's min_lane_changes. --min-score 0.7: the lowest mean today is stop_and_go's 0.75.
pfdrive-bench:
  stage: test
  image: debian:12
  timeout: 45 minutes
  script:
    - scripts/setup.sh build  # README, "Set-up"
    - >-
      build/pfdrive bench scenarios/*.yaml --planners pf --seeds 1-2 --duration 80 --jobs 2
      --out ci-bench --junit ci-bench/junit.xml --min-score 0.7
  after_script:
    # Also after a failed bench: the plots show what went wrong.
    - test -f ci-bench/results.csv && build/pfdrive plot ci-bench
  artifacts:
    when: always
    expire_in: 30 days
    paths:
      - ci-bench/junit.xml
      - ci-bench/summary.md
      - ci-bench/results.csv
      - ci-bench/plots/
      - ci-bench/runs/*/metrics.json
      - ci-bench/runs/*/stderr.txt
    reports:
      junit: ci-bench/junit.xml
