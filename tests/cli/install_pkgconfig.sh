# install_pkgconfig.sh: "cmake --install" puts the library, headers, tool and squeal.pc in a
# prefix, and a program built with pkg-config against it computes the thesis rotor's first mode.
. "$(dirname "$0")/lib.bash"
build=$(dirname "$SQUEAL")
prefix="$SQ_TEST_TMP/prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null || { fail "cmake --install"; finish; }
for f in bin/squeal include/squeal/sq_plate.h; do
  [ -e "$prefix/$f" ] || fail "installed $f"
done
pc=$(find "$prefix" -name squeal.pc | head -n 1)
[ -n "$pc" ] || { fail "squeal.pc installed"; finish; }
export PKG_CONFIG_PATH=$(dirname "$pc")
cat > "$SQ_TEST_TMP/user.c" <<'C'
#include <stdio.h>
#include <squeal/sq_plate.h>
int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    sq_disc d = {0.045, 0.133, 0.012, SQ_EDGE_CLAMPED, SQ_EDGE_FREE, {1.2e11, 0.211, 7200}};
    sq_plate_options opt;
    sq_plate_defaults(&opt);
    opt.count = 1;
    sq_plate_result m;
    if (sq_plate_run(ctx, &d, &opt, &m) != SQ_OK)
        return 1;
    printf("%.1f\n", m.modes[0].frequency_hz);
    sq_plate_result_free(&m);
    sq_ctx_free(ctx);
    return 0;
}
C
libdir=$(pkg-config --variable=libdir squeal)
cc -std=c11 "$SQ_TEST_TMP/user.c" $(pkg-config --cflags --libs squeal) -Wl,-rpath,"$libdir" \
  -o "$SQ_TEST_TMP/user" || fail "compile against the installed library with pkg-config"
checks=$((checks + 1))
# REFERENCES.md: thesis rotor (0,0) exact 951.3 Hz
[ "$("$SQ_TEST_TMP/user")" = "951.3" ] || fail "installed library computes 951.3 Hz"
finish
