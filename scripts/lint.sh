#!/usr/bin/env bash
# Static checks run by .ci/run: clang-tidy with the repository's .clang-tidy (function size: see there) over
# every source file of ours, and clang-format's layout (.clang-format) over every C++ file. Needs a
# configured build/ (its compile_commands.json): scripts/setup.sh build.
#
#   scripts/lint.sh          # both checks; exit 1 on any finding
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build_dir="${PFDRIVE_BUILD_DIR:-build}"
for tool in clang-tidy clang-format; do
  command -v "$tool" >/dev/null || { echo "lint: $tool is missing (Debian packages clang-tidy, clang-format)" >&2; exit 2; }
done
[[ -f "$build_dir/compile_commands.json" ]] || { echo "lint: no $build_dir/compile_commands.json: run scripts/setup.sh build" >&2; exit 2; }

mapfile -t sources < <(git ls-files 'src/*.cpp' 'baselines/*.cpp')
status=0
echo "lint: clang-tidy on ${#sources[@]} files"
tidy_out="$(mktemp)"
printf '%s\n' "${sources[@]}" | xargs -P "$(nproc)" -n 4 clang-tidy -p "$build_dir" --quiet >"$tidy_out" 2>/dev/null || true
if grep -E "(warning|error):" "$tidy_out" | sort -u; then status=1; fi
rm -f "$tidy_out"

if [[ "${PFDRIVE_LINT_FORMAT:-1}" == 1 ]]; then
  mapfile -t formatted < <(git ls-files 'src/*.[ch]pp' 'baselines/*.[ch]pp' 'bench/*.[ch]pp' 'tests/*.[ch]pp')
  echo "lint: clang-format on ${#formatted[@]} files"
  if ! clang-format --dry-run --Werror "${formatted[@]}" 2>/tmp/pfdrive_lint_format.$$; then
    grep -E "error:" /tmp/pfdrive_lint_format.$$ | cut -d: -f1 | sort -u | sed 's/^/lint: not formatted: /'
    status=1
  fi
  rm -f /tmp/pfdrive_lint_format.$$
fi
exit $status
