#!/bin/bash
# SPDX-License-Identifier: MIT
# The installed SDK end to end, as a user outside the source tree meets it: install armbench
# into a temporary prefix, build both examples/plugins/ projects out of tree against it
# (find_package and pkg-config), run them from the installed program by scenario name (a
# Table 2 with the C observer, the controller study with the C++ controller) and check the
# output: the C port's Table 2 scores equal the built-in linear observer's.
# Usage: test_installed_sdk.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" >/dev/null
for f in bin/armbench include/armbench/plugin.h include/armbench/plugin.hpp \
         share/cmake/armbench/armbenchConfig.cmake share/pkgconfig/armbench.pc \
         share/armbench/scenarios/er3_table2.json share/armbench/models/er3.xml \
         share/armbench/docs/plugins-sdk.md; do
  [ -e "$prefix/$f" ] || fail "install is missing $f"
done

# The Debian package holds the same tree (under /usr).
(cd "$build" && cpack -G DEB -B "$tmp/deb" >"$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log"; fail "cpack -G DEB"; }
dpkg-deb -c "$tmp"/deb/*.deb | awk '$1 !~ /^d/ {print $6}' | sed 's|^\./usr/||' | sort >"$tmp/deb.txt"
(cd "$prefix" && find . -type f | sed 's|^\./||' | sort) >"$tmp/tree.txt"
diff "$tmp/tree.txt" "$tmp/deb.txt" >/dev/null || fail "the .deb differs from the installed tree: $(diff "$tmp/tree.txt" "$tmp/deb.txt" | head -5)"

# Out of tree: copies of the examples, configured against the prefix only.
for ex in c_linear_observer cpp_pd_controller; do
  cp -r "$src/examples/plugins/$ex" "$tmp/$ex"
  cmake -S "$tmp/$ex" -B "$tmp/$ex/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
    >"$tmp/$ex.log" 2>&1 || { cat "$tmp/$ex.log"; fail "configure $ex"; }
  cmake --build "$tmp/$ex/build" >>"$tmp/$ex.log" 2>&1 || { cat "$tmp/$ex.log"; fail "build $ex"; }
done
# pkg-config finds the headers too.
cflags=$(PKG_CONFIG_PATH="$prefix/share/pkgconfig" pkg-config --cflags armbench | xargs)
[ -e "${cflags#-I}/armbench/plugin.h" ] || fail "pkg-config --cflags armbench gave '$cflags'"
cc $cflags -shared -fPIC -std=c99 -o "$tmp/libpc_linear.so" "$src/examples/plugins/c_linear_observer/c_linear.c" \
  || fail "build with pkg-config flags"

ab=$prefix/bin/armbench
cd "$tmp"  # no checkout here: scenarios come from $prefix/share/armbench by name
"$ab" validate er3_table2 >"$tmp/validate.txt" || fail "armbench validate er3_table2"
grep -q "^$prefix/share/armbench/scenarios/er3_table2.json: ok .*model $prefix/share/armbench/models/er3.xml" \
  "$tmp/validate.txt" || fail "er3_table2 by name is not the installed one: $(cat "$tmp/validate.txt")"
"$ab" list --plugin "$tmp/c_linear_observer/build/libc_linear.so" >"$tmp/list.txt" \
  || fail "armbench list --plugin"
grep -q '^  c_linear: ' "$tmp/list.txt" || fail "armbench list does not show c_linear"
"$ab" run er3_table2 --plugin "$tmp/c_linear_observer/build/libc_linear.so" \
  --set 'observers[+]={"kind":"c_linear"}' --set duration=1.5 --quiet --out "$tmp/t2" \
  >"$tmp/t2.txt" || fail "Table 2 run with c_linear"
python3 - "$tmp/t2" "$prefix" <<'PY' || fail "Table 2 output"
import json, sys
out, prefix = sys.argv[1], sys.argv[2]
m = json.load(open(out + "/metrics.json"))
s = json.load(open(out + "/scenario.json"))
port, builtin = dict(m["observers"]["c_linear"]), dict(m["observers"]["linear"])
assert port.pop("kind") == "c_linear" and builtin.pop("kind") == "linear"
assert port == builtin, "c_linear's scores differ from linear's"
assert s["provenance"]["plugins"][0]["version"] == "c_linear 1.0"
PY
# The controller study with the C++ controller as a third variant beside the paper's two.
"$ab" run arm3_sim1 --plugin "$tmp/cpp_pd_controller/build/libmy_pd.so" \
  --set 'variants[+]={"name":"my_pd","set":{"controller":{"kind":"my_pd"}}}' --set duration=2 \
  --quiet --frame 1 "$tmp/frame.png" --out "$tmp/cmp" >"$tmp/cmp.txt" \
  || fail "controller comparison with my_pd"
[ -s "$tmp/frame.png" ] || fail "frame of the comparison missing"
grep -q "my_pd 0\.[0-9]* s" "$tmp/cmp.txt" || fail "the stability claim does not list my_pd: $(cat "$tmp/cmp.txt")"
python3 - "$tmp/cmp" <<'PY' || fail "comparison output"
import json, sys
s = json.load(open(sys.argv[1] + "/my_pd/scenario.json"))
assert s["controller"]["kind"] == "my_pd", s["controller"]
PY
echo "ok: installed SDK, out-of-tree examples, Table 2 port equal, controller comparison"
