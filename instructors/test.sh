#!/usr/bin/env bash
# The instructors' checks after both test suites (tools/test.sh runs this): the sandbox tests
# again and again, four at a time, so that a race shows as a failure, not as bad luck (the
# sandbox runs several programs at once when tests or gradings run in parallel); then the
# image, PFM and glTF readers fuzzed for 60 s each under ASan+UBSan (fuzz/run.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
echo "== sandbox, repeated"
ctest --preset release -R '^SandboxedRun\.' -j4 --repeat until-fail:20 --output-on-failure | grep -v -e ' Passed ' -e ' Start '
echo "== fuzz"
instructors/fuzz/run.sh 60
