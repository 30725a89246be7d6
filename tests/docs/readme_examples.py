#!/usr/bin/env python3
"""The README's C++ and Python examples, run as written. Standard library only.

  readme_examples.py SOURCE_DIR cpp OUT.cpp     writes the ```cpp block as a program: its #include lines, then
                                                the rest as the body of main(), which fails unless the solve
                                                converged (CMake builds it against libarap; CTest runs it)
  readme_examples.py SOURCE_DIR python WORK     runs the ```python block in WORK, where data/ is the source tree's,
                                                with the module on PYTHONPATH, and checks what it wrote

Each example runs in a folder of its own with data/ linked in, as a user runs it from the checkout."""

import os
import re
import shutil
import subprocess
import sys


def block(source_dir, language):
    """The first fenced block of `language` in README.md, as text."""
    with open(os.path.join(source_dir, "README.md"), encoding="utf-8") as stream:
        match = re.search(r"^```" + language + r"\n(.*?)^```$", stream.read(), re.M | re.S)
    if not match:
        sys.exit(f"FAIL: README.md has no ```{language} block.")
    return match.group(1)


def write_cpp(source_dir, out):
    lines = block(source_dir, "cpp").splitlines()
    includes = [line for line in lines if line.startswith("#include")]
    body = [line for line in lines if not line.startswith("#include") and line.strip()]
    program = ["// Generated from README.md's C++ example by tests/docs/readme_examples.py; do not edit."]
    program += includes + ["", "int main() {"] + ["  " + line for line in body]
    program += ["  return report.converged ? 0 : 1;", "}", ""]
    text = "\n".join(program)
    # Rewritten only when it changes, so that a README edit elsewhere does not rebuild it.
    if not os.path.exists(out) or open(out, encoding="utf-8").read() != text:
        with open(out, "w", encoding="utf-8") as stream:
            stream.write(text)


def prepare(source_dir, work):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    os.symlink(os.path.join(source_dir, "data"), os.path.join(work, "data"))


def run_python(source_dir, work):
    prepare(source_dir, work)
    code = block(source_dir, "python") + "\nassert report.converged, report\n"
    result = subprocess.run([sys.executable, "-c", code], cwd=work, capture_output=True, text=True)
    sys.stdout.write(result.stdout + result.stderr)
    if result.returncode != 0:
        sys.exit("FAIL: the README's Python example exited with status %d." % result.returncode)
    check_output(work)


def check_output(work):
    written = os.path.join(work, "spot_bent.obj")
    if not os.path.exists(written):
        sys.exit("FAIL: the example did not write spot_bent.obj.")
    with open(written, "rb") as a, open(os.path.join(work, "data", "spot_textured.obj"), "rb") as b:
        if a.read() == b.read():
            sys.exit("FAIL: spot_bent.obj is the input: nothing moved.")
    print("PASS: the example wrote spot_bent.obj, deformed.")


def run_program(source_dir, program, work):
    prepare(source_dir, work)
    result = subprocess.run([program], cwd=work, capture_output=True, text=True)
    sys.stdout.write(result.stdout + result.stderr)
    if result.returncode != 0:
        sys.exit("FAIL: the README's C++ example exited with status %d." % result.returncode)
    check_output(work)


if __name__ == "__main__":
    source, mode = sys.argv[1], sys.argv[2]
    if mode == "cpp":
        write_cpp(source, sys.argv[3])
    elif mode == "python":
        run_python(source, sys.argv[3])
    elif mode == "run":
        run_program(source, sys.argv[3], sys.argv[4])
    else:
        sys.exit(__doc__)
