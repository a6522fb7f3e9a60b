#!/usr/bin/env bash
# The main job, headless, on the embedded defaults: installs what the `cogddn` program needs,
# builds only it (the test command builds and installs the rest), then
# runs one CogDDN episode in generated house 7 and prints its chain of thought. The run
# directory (trace.jsonl, frames/, topdown.png) goes to a fresh folder under runs/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/setup.sh --main
./scripts/build.sh --main
./build/cli/cogddn run --seed 7 --demand "I am thirsty"
