# architecture_doc.sh: docs/architecture.md matches the tree: one row per module of src/, with
# its public header (present in include/squeal/) and exactly the dependencies that its
# src/<module>/CMakeLists.txt declares.
. "$(dirname "$0")/lib.bash"
doc="$SQ_SOURCE_DIR/docs/architecture.md"
[ -f "$doc" ] || { fail "docs/architecture.md exists"; finish; }
# rows: | `module` | `sq_x.h` | `dep` `dep` ... (or -) | job |
rows=$(grep -E '^\| `[a-z]+` \| `sq_[a-z]+\.h` \|' "$doc")
for dir in "$SQ_SOURCE_DIR"/src/*/; do
  m=$(basename "$dir")
  checks=$((checks + 1))
  row=$(printf '%s\n' "$rows" | grep -E "^\| \`$m\` \|")
  [ -n "$row" ] || { fail "docs/architecture.md has a row for module $m"; continue; }
  header=$(printf '%s' "$row" | awk -F'|' '{print $3}' | tr -d ' `')
  [ -f "$SQ_SOURCE_DIR/include/squeal/$header" ] || fail "$m: header $header exists"
  doc_deps=$(printf '%s' "$row" | awk -F'|' '{print $4}' | tr -d '`' | tr ' ' '\n' | grep -E '^[a-z]+$' | sort | tr '\n' ' ')
  cm_deps=$(tr '\n' ' ' < "$dir/CMakeLists.txt" | sed -nE 's/.*sq_module\([a-z]+( DEPENDS ([a-z ]+))?( LIBS.*|\).*)/\2/p' | tr ' ' '\n' | grep -E '^[a-z]+$' | sort | tr '\n' ' ')
  [ "$doc_deps" = "$cm_deps" ] || fail "$m: docs/architecture.md says it depends on '$doc_deps', CMake '$cm_deps'"
done
count=$(printf '%s\n' "$rows" | grep -c .)
modules=$(ls -d "$SQ_SOURCE_DIR"/src/*/ | wc -l)
checks=$((checks + 1))
[ "$count" -eq "$modules" ] || fail "docs/architecture.md lists $count modules, src/ has $modules"
finish
