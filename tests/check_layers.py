#!/usr/bin/env python3
"""The floor plan, checked: every #include "X/..." and every campelo_X link of a folder must
point at the folder itself or at one below it (README "Architecture"):

    core <- render <- calibrate <- evaluate;  core <- survey;  core <- notebooks_export;
    app/ may use every library; tests/ may use anything.

The public tier include/campelo/ includes no internal header ("X/..."), only its own headers
(<campelo/...>); python/ (the bindings) includes only the public tier. Each public header is
implemented by one library (PUBLIC_OWNER), and a library, or another public header, may include
it only where it may use that library.

Inside render/, the rooms hold the order a frame is made in (docs/design/render_rooms.md):
a room may include itself and the rooms before it, never one after it, and lines/ and media/
(the two branches that run side by side) never include each other. No source file lies in
render/ outside a room.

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
ALLOWED["include/campelo"] = {"include/campelo"}
ALLOWED["app"] = LIBRARIES | {"app", "include/campelo"}
ALLOWED["python"] = {"python"}

# The public tier's headers and the library that implements each (None: the umbrella header).
PUBLIC_OWNER = {"error": "core", "image": "core", "version": "core", "mesh": "render",
                "style": "render", "view": "render", "render": "render", "fit": "calibrate",
                "evaluate": "evaluate", "survey": "survey", "campelo": None}
PUBLIC_INCLUDE = re.compile(r'^\s*#\s*include\s+<campelo/(\w+)\.h>', re.M)

# render/'s rooms in the order a frame is made; rooms of one rank are side by side.
RENDER_ROOMS = [["scene"], ["style"], ["view"], ["sheet"], ["gbuffer"], ["lines", "media"],
                ["composite"], ["output"], ["exemplar"], ["reference"], ["frame"]]
ROOM_RANK = {room: rank for rank, rooms in enumerate(RENDER_ROOMS) for room in rooms}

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
    problems += public_problems(root)
    problems += room_problems(root)
    for p in problems:
        print("layer violation:", p)
    print(f"checked the floor plan of {len(ALLOWED)} folders: {len(problems)} violations")
    return 1 if problems else 0


def public_problems(root):
    """<campelo/X.h> only where X's library may be used; the umbrella only outside libraries."""
    problems = []
    public = root / "include" / "campelo"
    for module in ALLOWED:
        folder = root / module
        for source in sorted(folder.rglob("*")):
            if source.suffix not in {".h", ".cpp", ".in"}:
                continue
            if module == "include/campelo":
                owner = PUBLIC_OWNER.get(source.name.split(".")[0], "?")
                allowed = ALLOWED.get(owner, set(ALLOWED)) if owner else set(ALLOWED)
            else:
                allowed = ALLOWED[module] if module in LIBRARIES else set(ALLOWED)
            for header in PUBLIC_INCLUDE.findall(source.read_text(errors="replace")):
                if header not in PUBLIC_OWNER:
                    problems.append(f"{source.relative_to(root)}: includes <campelo/{header}.h>, "
                                    "which is not in the public tier")
                    continue
                owner = PUBLIC_OWNER[header]
                if (owner is None and module in LIBRARIES) or (owner and owner not in allowed):
                    problems.append(f"{source.relative_to(root)}: includes <campelo/{header}.h> "
                                    f"({module} may not use {owner or 'the umbrella header'})")
    if public.is_dir():
        for header in sorted(public.glob("*.h*")):
            if header.name.split(".")[0] not in PUBLIC_OWNER:
                problems.append(f"{header.relative_to(root)}: a public header no library owns "
                                "(PUBLIC_OWNER)")
    return problems


def room_of(path):
    """render/ROOM/... → ROOM (None for anything else)."""
    parts = pathlib.PurePosixPath(path).parts
    return parts[1] if len(parts) > 2 and parts[0] == "render" else None


def room_problems(root):
    render = root / "render"
    if not render.is_dir():
        return []
    problems = []
    for source in sorted(render.rglob("*")):
        if source.suffix not in {".h", ".cpp", ".in"}:
            continue
        relative = source.relative_to(root).as_posix()
        room = room_of(relative)
        if room not in ROOM_RANK:
            problems.append(f"{relative}: lies in render/ outside a room "
                            f"({', '.join(ROOM_RANK)})")
            continue
        for included in INCLUDE.findall(source.read_text(errors="replace")):
            target = room_of(included)
            if target is None:
                continue
            if target not in ROOM_RANK:
                problems.append(f"{relative}: includes {included}, which is in no room")
            elif ROOM_RANK[target] > ROOM_RANK[room]:
                problems.append(f"{relative}: includes {included} "
                                f"(render/{room} comes before render/{target})")
            elif ROOM_RANK[target] == ROOM_RANK[room] and target != room:
                problems.append(f"{relative}: includes {included} "
                                f"(render/{room} and render/{target} run side by side)")
    return problems


def self_test():
    """The checker must see an upward include and an upward link in a made-up tree."""
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        t = pathlib.Path(tmp)
        (t / "core").mkdir()
        (t / "survey").mkdir()
        (t / "core" / "a.h").write_text('#include "render/frame/renderer.h"\n')
        (t / "survey" / "CMakeLists.txt").write_text("target_link_libraries(x campelo_render)\n")
        if main(t) != 1:
            print("self-test failed: violations went unnoticed")
            return 1
    # Each room rule alone must fail a tree that is otherwise clean.
    cases = {
        "an upward include between rooms": ("render/view/camera.h", '#include "render/frame/renderer.h"\n'),
        "lines/ including media/": ("render/lines/a.h", '#include "render/media/wash.h"\n'),
        "a file outside a room": ("render/loose.cpp", "int x;\n"),
    }
    for what, (path, text) in cases.items():
        with tempfile.TemporaryDirectory() as tmp:
            t = pathlib.Path(tmp)
            (t / "render" / "scene").mkdir(parents=True)
            (t / "render" / "scene" / "mesh.h").write_text("#pragma once\n")
            (t / "render" / "media").mkdir()
            (t / "render" / "media" / "wash.h").write_text('#include "render/scene/mesh.h"\n')
            if main(t) != 0:
                print("self-test failed: a clean tree of rooms was refused")
                return 1
            (t / path).parent.mkdir(parents=True, exist_ok=True)
            (t / path).write_text(text)
            if main(t) != 1:
                print(f"self-test failed: {what} went unnoticed")
                return 1
    # The public tier: an internal include in it, python/ reaching an internal header, and a
    # library including a public header of a library above it.
    cases = {
        "an internal include in the public tier": ("include/campelo/mesh.h", '#include "core/image.h"\n'),
        "python/ including an internal header": ("python/m.cpp", '#include "core/image.h"\n'),
        "core including the public render header": ("core/a.cpp", "#include <campelo/render.h>\n"),
        "a public header including one above it": ("include/campelo/survey.h", "#include <campelo/render.h>\n"),
    }
    for what, (path, text) in cases.items():
        with tempfile.TemporaryDirectory() as tmp:
            t = pathlib.Path(tmp)
            for folder in ("include/campelo", "python", "core"):
                (t / folder).mkdir(parents=True)
            (t / "include/campelo/image.h").write_text("#pragma once\n")
            (t / "python/ok.cpp").write_text("#include <campelo/campelo.h>\n")
            (t / "core/ok.cpp").write_text("#include <campelo/image.h>\n")
            if main(t) != 0:
                print("self-test failed: a clean public tier was refused")
                return 1
            (t / path).write_text(text)
            if main(t) != 1:
                print(f"self-test failed: {what} went unnoticed")
                return 1
    print("self-test: an upward include and an upward link are both caught, and so are an "
          "upward include between render/'s rooms, lines/ and media/ including each other, "
          "a file outside a room, an internal include in the public tier or in python/, and a "
          "public header used below its library")
    return 0


if __name__ == "__main__":
    if sys.argv[1:2] == ["--self-test"]:
        sys.exit(self_test())
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
