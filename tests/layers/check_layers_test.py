#!/usr/bin/env python3
"""The layer check itself (scripts/check_layers, docs/architecture.md) on small trees and
libraries made here: each upward dependency must fail, naming its place, and the same tree or
libraries without it must pass; a check that passed everything would fail this test.

  check_layers_test.py CHECK_LAYERS CXX AR WORK_DIR
"""
import os
import shutil
import subprocess
import sys

check, cxx, ar, work = sys.argv[1:5]


def run(*args):
    r = subprocess.run([sys.executable, check] + list(args), capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def expect(condition, what, output):
    if not condition:
        sys.exit(f"FAILED: {what}\n{output}")
    print(f"ok: {what}")


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


shutil.rmtree(work, ignore_errors=True)
tree = os.path.join(work, "tree")
write(os.path.join(tree, "src/CMakeLists.txt"), "set(CAPSPH_LAYERS core scene kernels solver)\n")
write(os.path.join(tree, "src/core/types.hpp"), "#pragma once\n")
write(os.path.join(tree, "src/scene/scene.hpp"), '#pragma once\n#include "core/types.hpp"\n')
write(os.path.join(tree, "kernels/forces/pair.hpp"), '#pragma once\n#include "scene/scene.hpp"\n')
write(os.path.join(tree, "src/solver/run.cpp"), '#include "forces/pair.hpp"\n')
code, out = run("--root", tree)
expect(code == 0, "a tree whose includes go down passes", out)

# An upward include: core includes the solver (line 3), a kernel includes the solver.
write(os.path.join(tree, "src/core/types.hpp"), '#pragma once\n\n#include "solver/run.hpp"\n')
write(os.path.join(tree, "kernels/forces/pair.hpp"), '#pragma once\n#include "solver/run.hpp"\n')
code, out = run("--root", tree)
expect(code == 1, "an upward include fails", out)
expect("src/core/types.hpp:3: layer 'core' includes solver/run.hpp" in out,
       "the message names the file, the line and the header", out)
expect("kernels/forces/pair.hpp:2: layer 'kernels'" in out, "a kernel's upward include fails", out)

# A directory of src/ in no layer.
write(os.path.join(tree, "src/core/types.hpp"), "#pragma once\n")
write(os.path.join(tree, "kernels/forces/pair.hpp"), "#pragma once\n")
write(os.path.join(tree, "src/extra/x.hpp"), "#pragma once\n")
code, out = run("--root", tree)
expect(code == 1 and "src/extra: a directory in no layer" in out,
       "a directory in no layer fails", out)

# Libraries: core's object needs upper(), which only the scene library defines.
def library(name, source):
    src, obj, lib = (os.path.join(work, name + ext) for ext in (".cpp", ".o", ".a"))
    write(src, source)
    subprocess.run([cxx, "-c", src, "-o", obj], check=True)
    if os.path.exists(lib):
        os.remove(lib)
    subprocess.run([ar, "rcs", lib, obj], check=True)
    return lib


shutil.rmtree(os.path.join(tree, "src/extra"))
core = library("core", "int upper();\nint lower() { return upper() + 1; }\n")
scene = library("scene", "int upper() { return 1; }\n")
code, out = run("--root", tree, "--symbols", f"core={core}", f"scene={scene}")
expect(code == 1 and "layer 'core' needs _Z5upperv, defined only by layer 'scene'" in out,
       "a symbol only a higher layer defines fails, naming the object file", out)
expect("core.o" in out, "the message names the object file", out)
core = library("core", "int lower() { return 1; }\n")
scene = library("scene", "int lower();\nint upper() { return lower() + 1; }\n")
code, out = run("--root", tree, "--symbols", f"core={core}", f"scene={scene}")
expect(code == 0, "libraries whose symbols go down pass", out)
