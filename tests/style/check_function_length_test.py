#!/usr/bin/env python3
"""scripts/check-function-length.py on a C++ file whose functions' extents are counted by hand: what it
lists (first line, length, name), what it does not (namespaces, classes, structs, enums, variables,
declarations, braces in literals and comments), and its exit status at and below the longest length.

  check_function_length_test.py SCRIPT
"""
import subprocess
import sys
import tempfile
from pathlib import Path

# Its functions, lines counted from 1: one_line 15, multi_line 22-35 (its template line first;
# braces in a string, a character, a raw string and comments), c_linkage 38-39 (in extern "C"),
# Holder::Holder 48-51 (braces in its initialiser list), operator== 52, Point_norm 53-56 (its `{` on
# a line of its own). Not functions: the macro, the struct and its method, the enum, the lambda and
# the array variables, the declaration, the class.
SOURCE = r'''#include <string>
#define BLOCK(x) \
  { x; }
namespace srlv {
namespace {
struct Point {
  double x_m = 0;
  double norm() const {
    return x_m;
  }
};
enum class Kind {
  a,
};
int one_line() { return 1; }
const auto twice = [](int x) {
  return 2 * x;
};
const int kTable[] = {
    1, 2};
int declared(int x);
template <typename T,
          typename = void>
T
  multi_line(T a,
             T b = {}) {
  const char* s = "}{ \" }";
  char c = '}';
  const char* raw = R"(
}
)";
  int big = 1'000'000;  // }
  /* { */
  return a;
}
}  // namespace
extern "C" {
void c_linkage() {
}
}
class Holder {
 public:
  explicit Holder(int a);
 private:
  int a_ = 0;
  int b_[2] = {};
};
Holder::Holder(int a)
    : a_{a}, b_{{a}, {a}} {
  a_ += 1;
}
bool operator==(const Point& a, const Point& b) { return a.x_m == b.x_m; }
double Point_norm(const Point& p)
{
  return p.norm();
}
}  // namespace srlv
'''

EXPECTED = [  # (first line, length, name), longest first as the script sorts them
    (22, 14, "multi_line"),
    (48, 4, "Holder::Holder"),
    (53, 4, "Point_norm"),
    (38, 2, "c_linkage"),
    (15, 1, "one_line"),
    (52, 1, "operator=="),
]


def run(script, root, limit):
    return subprocess.run([sys.executable, script, "--root", str(root), "--limit", str(limit), "sample.cpp"],
                          capture_output=True, text=True)


def main():
    script = sys.argv[1]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        (root / "sample.cpp").write_text(SOURCE)
        every = run(script, root, 0)
        listed = [line for line in every.stdout.splitlines() if line]
        expected = [f"sample.cpp:{first}: {name}, {length} line{'s' if length > 1 else ''}"
                    for first, length, name in EXPECTED]
        if listed != expected:
            failures.append("--limit 0 lists\n  " + "\n  ".join(listed) + "\nnot\n  " + "\n  ".join(expected))
        if every.returncode != 1:
            failures.append(f"--limit 0 exits {every.returncode}, not 1")
        at_longest = run(script, root, 14)
        if at_longest.returncode != 0 or at_longest.stdout:
            failures.append(f"--limit 14 exits {at_longest.returncode} and prints {at_longest.stdout!r}: a function of "
                            "exactly the limit is not over it")
        below = run(script, root, 13)
        if below.returncode != 1 or below.stdout.splitlines() != [expected[0]]:
            failures.append(f"--limit 13 exits {below.returncode} and prints {below.stdout!r}")
    for f in failures:
        print("FAIL:", f)
    if not failures:
        print(f"ok: {len(EXPECTED)} functions found with their extents; the limit's bound holds")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
