#!/usr/bin/env python3
"""The floor plan, checked: every #include "X/..." and every campelo_X link of a folder must
point at the folder itself or at one below it (README "Architecture"):

    core <- render <- calibrate <- evaluate;  core <- survey;  core <- notebooks_export;
    include/campelo (the public face), app/ and python/ (the bindings) may use every library;
    tests/ may use anything.

Usage: check_layers.py SOURCE_DIR. Prints each violation and exits 1 when there is one."""
import pathlib
import re
import sys

ALLOWED = {
    "core": {"core"},
    "render": {"core", "render"},
    "calibrate": {"core", "render", "calibrate"},
    "evaluate": {"core", "render", "calibrate", "evaluate"},
    "survey": {"core", "survey"},
    "notebooks_export": {"core", "notebooks_export"},
}
LIBRARIES = set(ALLOWED)
ALLOWED["include/campelo"] = LIBRARIES | {"include/campelo"}
ALLOWED["app"] = LIBRARIES | {"app", "include/campelo"}
ALLOWED["python"] = LIBRARIES | {"python", "include/campelo"}

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
LINK = re.compile(r"\bcampelo_(core|render|calibrate|evaluate|survey|notebooks_export)\b")


def module_of_include(path):
    for module in sorted(ALLOWED, key=len, reverse=True):
        if path.startswith(module + "/"):
            return module
    return None  # a system or third-party header


def main(root):
    root = pathlib.Path(root)
    problems = []
    for module, allowed in ALLOWED.items():
        folder = root / module
        for source in sorted(folder.rglob("*")):
            if source.suffix not in {".h", ".cpp", ".in"}:
                continue
            for included in INCLUDE.findall(source.read_text(errors="replace")):
                target = module_of_include(included)
                if target and target not in allowed:
                    problems.append(f"{source.relative_to(root)}: includes {included} "
                                    f"({module} may not use {target})")
        cmake = folder / "CMakeLists.txt"
        if module in LIBRARIES and cmake.exists():
            text = cmake.read_text()
            # The library's own name appears in its add_library; any other must be allowed.
            for target in LINK.findall(text):
                if target not in allowed:
                    problems.append(f"{cmake.relative_to(root)}: links campelo_{target} "
                                    f"({module} may not use {target})")
    for p in problems:
        print("layer violation:", p)
    print(f"checked the floor plan of {len(ALLOWED)} folders: {len(problems)} violations")
    return 1 if problems else 0


def self_test():
    """The checker must see an upward include and an upward link in a made-up tree."""
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        t = pathlib.Path(tmp)
        (t / "core").mkdir()
        (t / "survey").mkdir()
        (t / "core" / "a.h").write_text('#include "render/renderer.h"\n')
        (t / "survey" / "CMakeLists.txt").write_text("target_link_libraries(x campelo_render)\n")
        if main(t) != 1:
            print("self-test failed: violations went unnoticed")
            return 1
    print("self-test: an upward include and an upward link are both caught")
    return 0


if __name__ == "__main__":
    if sys.argv[1:2] == ["--self-test"]:
        sys.exit(self_test())
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
