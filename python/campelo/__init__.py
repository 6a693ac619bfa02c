"""campelo: 3D scans drawn in the manner of a 16th-century pen, wash and white-heightening
drawing (Campelo, "Alegoria à Prudência"), with the scorer and the questionnaire analysis.

A thin layer over the C++ library (include/campelo/campelo.h):

    import campelo
    mesh = campelo.load_mesh("igea.ply")
    passes = campelo.render(mesh, "campelo", width=512, height=512)
    passes["final"]            # 512×512×3 float32 NumPy array, a view of the render's buffer

Drawing by example: `ex = campelo.load_exemplar(scan, rect=(x, y, w, h), polygon=[(x, y), ...],
paper=(x, y, w, h))`, then `campelo.render(mesh, exemplar=ex)`.

Errors in your data raise campelo.InputError (a ValueError) with the message the command-line
tool prints.
"""
from ._campelo import (Exemplar, InputError, Mesh, Renderer, Style, __version__, default_scene,
                       evaluate, load_exemplar, load_mesh, profile, read_image, render,
                       write_image)
from . import survey

__all__ = ["Exemplar", "InputError", "Mesh", "Renderer", "Style", "__version__", "default_scene",
           "evaluate", "load_exemplar", "load_mesh", "profile", "read_image", "render", "survey",
           "write_image"]
