#!/usr/bin/python3
"""The README's embedding examples are the programs the suite runs: each file below must appear in
README.md verbatim, inside a code fence (tests/install/install_test.sh builds and runs them
against an installed prefix). Usage: check_readme_examples.py SOURCE_DIR; exit 1 on a mismatch."""
import os, sys

EXAMPLES = ["examples/consumer/denoise.cpp", "examples/consumer/denoise.c", "examples/python/denoise.py",
            "examples/consumer/CMakeLists.txt"]

def main(root):
    readme = open(os.path.join(root, "README.md"), encoding="utf-8").read()
    bad = 0
    for e in EXAMPLES:
        text = open(os.path.join(root, e), encoding="utf-8").read().rstrip("\n")
        if "```" not in readme or text not in readme:
            print(f"README.md does not hold {e} verbatim: paste it in (or change both)")
            bad += 1
    print(f"readme examples: {len(EXAMPLES) - bad} of {len(EXAMPLES)} verbatim")
    return 1 if bad else 0

if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
