#!/usr/bin/env bash
# cmake --install into a temporary prefix, then: the Python module imports from the prefix (not
# the build tree) and loads a scenario; examples/print_shares.cpp compiles against the installed
# headers alone and links against the installed libraries, and the program runs.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR PYTHON CXX
set -euo pipefail
build=$1 source=$2 python=$3 cxx=$4
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > "$prefix/install.log"

for f in include/quern/quern.h bin/quern lib/libquern_api.a lib/libquern_engine.a \
         lib/python3/dist-packages/quern/__init__.py; do
  [ -e "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
ls "$prefix"/lib/python3/dist-packages/quern/_quern*.so > /dev/null

# The installed module, from a folder outside both trees.
cd "$prefix"
PYTHONPATH="$prefix/lib/python3/dist-packages" "$python" - "$source" <<'PY'
import os, sys
import quern
assert quern.__file__.startswith(os.getcwd()), quern.__file__
s = quern.Scenario.load(os.path.join(sys.argv[1], "scenarios", "goat_grinding.yaml"))
s.set("contact.stiffness_N_per_m", 5e4)
assert s.effective()["contact"]["stiffness_N_per_m"] == 5e4
print("installed quern module:", quern.__file__)
PY

# The public headers need nothing from engine/: compile with only the prefix on the include path.
"$cxx" -std=c++20 -fsyntax-only -I "$prefix/include" "$source/examples/print_shares.cpp"
"$cxx" -std=c++20 -O2 -fopenmp -I "$prefix/include" "$source/examples/print_shares.cpp" \
  -L "$prefix/lib" -lquern_api -lquern_generators -lquern_engine \
  $(pkg-config --libs bullet-float64) -lassimp -lyaml-cpp -llzma -o "$prefix/print_shares"
"$prefix/print_shares" "$source/scenarios/goat_grinding.yaml" \
  "geometry={generator: goat_jaw, recipe: ../assets/goat/goat_jaw.yaml, recipe_overrides: {edge_mm: 1.0}}" time.duration_s=0.04 | tee "$prefix/out.txt"
grep -q "^static_clench" "$prefix/out.txt"
echo "installed headers, libraries, CLI and Python module work from $prefix"
