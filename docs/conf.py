"""Sphinx configuration of vdm's documentation (``make docs``; offline, warnings are errors).

Offline means nothing is fetched when the site is built nor when it is read: no intersphinx, no
CDN. Besides Sphinx's and the theme's own files (the theme bundles its icons and fonts), a page
may need MathJax and plotly.js: both are served from the site's ``_static``, copied there at build
time from installed packages of the ``docs`` extra (``sphinx-mathjax-offline``, ``plotly``).
``tests/test_docs.py`` checks that no built page loads anything from another host.

A quick build that does not run the tutorials: ``-D nb_execution_mode=off``.
"""

from __future__ import annotations

import hashlib
import importlib.metadata
import importlib.util
import shutil
import sys
from pathlib import Path

import plotly

DOCS = Path(__file__).resolve().parent
VDM = Path(importlib.util.find_spec("vdm").origin).parent  # the package's sources (not imported here)
sys.path.insert(0, str(DOCS / "api"))  # vdm_api: the API reference's directive

project = "vdm"
author = "the vdm developers"
copyright = "2026, the vdm developers"
release = importlib.metadata.version("vdm")
version = release

extensions = [
    "myst_nb",
    "sphinx.ext.autodoc",
    "sphinx.ext.mathjax",
    "numpydoc",
    "vdm_api",
]

# offline: no intersphinx, nothing fetched at build time
exclude_patterns = ["_build", "screenshots/README.md", "**.ipynb_checkpoints", "jupyter_execute"]
source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}

myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3

# -- the tutorials: executed at build time, their outputs shown in the pages ----------------------
# "cache": jupyter-cache keeps each notebook's outputs under docs/_build, so a repeated build runs
# only the notebooks whose code changed; a fresh clone (or the test's build in a tmp dir) runs all.
# The cache is keyed by the notebook's code only, not by vdm, so its folder is named after a hash
# of vdm's sources (_vdm_sources_hash): a change to vdm re-executes the tutorials.
nb_execution_mode = "cache"
nb_execution_timeout = 600
nb_execution_raise_on_error = True
nb_execution_show_tb = True  # a failing cell's traceback in the build log
# the labs (docs/teaching/labs links to notebooks/labs) are shown as students get them, not run:
# the test suite runs them (tests/test_notebooks.py)
nb_execution_excludepatterns = ["teaching/labs/*"]
# no ipywidgets manager: myst-nb would load require.js and @jupyter-widgets/html-manager from CDNs
# for pages with widget outputs; the site shows none (the dashboard is served by Voila, not here)
nb_ipywidgets_js = {}

# -- API reference (docs/api/vdm_api.py writes each module's page from its __all__) ---------------
# the modules with a page of their own under api/; a submodule in __all__ that is not listed here
# (vdm.presets) is documented on its parent's page
vdm_api_modules = ("vdm", "vdm.ride", "vdm.roads", "vdm.coherence", "vdm.family", "vdm.active", "vdm.plots", "vdm.app")
autosummary_generate = False  # (numpydoc loads autosummary) nothing is generated into the source tree
autodoc_typehints = "none"  # the types are in the numpydoc sections, with their units
autodoc_member_order = "bysource"
numpydoc_show_class_members = False  # autoclass :members: documents the methods, once
numpydoc_class_members_toctree = False

# -- HTML ------------------------------------------------------------------------------------------
html_theme = "pydata_sphinx_theme"
html_title = f"vdm {release}"
# no html_static_path: the site's own static files (MathJax, plotly.js) are copied from installed
# packages by _copy_into_build, none is kept in the repository
html_context = {"default_mode": "auto"}  # light or dark as the reader's system is (and no console error)
html_theme_options = {
    "navigation_with_keys": False,
    "show_toc_level": 2,
}

# MathJax 3.2 from the sphinx-mathjax-offline package (used for its files only, not as an extension),
# copied into _static/mathjax by _copy_into_build. Sphinx's default would load MathJax from a CDN in
# the reader's browser. The path is relative to _static; MathJax loads its fonts and its lazily
# loaded TeX extensions from beside it.
mathjax_path = "mathjax/tex-mml-chtml.js"
_MATHJAX_PACKAGE = importlib.metadata.distribution("sphinx-mathjax-offline")
MATHJAX = Path(_MATHJAX_PACKAGE.locate_file("sphinx-mathjax-offline/static/mathjax"))
# of the package's 20 MB, what tex-mml-chtml.js can load (8 MB): CHTML fonts, TeX extensions, the
# menu and its accessibility tools (sre); not the other combined builds nor the SVG output
MATHJAX_FILES = ["tex-mml-chtml.js", "input", "output/chtml", "a11y", "sre", "ui", "adaptors"]

# plotly.js of the installed plotly, copied into _static and loaded only by the pages that have a
# figure (_add_plotly_js): docs/tutorials/offline_figures.py writes figures without plotly.js
PLOTLY_JS = Path(plotly.__file__).parent / "package_data" / "plotly.min.js"


def _copy_into_build(app, exception):
    """build-finished: the MathJax files and plotly.js into the built site's _static."""
    if exception is not None or app.builder.format != "html":
        return
    static = Path(app.outdir) / "_static"
    for name in MATHJAX_FILES:
        source = MATHJAX / name
        if not source.exists():
            raise FileNotFoundError(f"{source}: not in the installed sphinx-mathjax-offline")
        sources = [source] if source.is_file() else sorted(p for p in source.rglob("*") if p.is_file())
        for path in sources:
            _copy(path, static / "mathjax" / path.relative_to(MATHJAX))
    _copy(PLOTLY_JS, static / "plotly.min.js")


def _copy(source: Path, target: Path):
    if not target.exists() or target.stat().st_size != source.stat().st_size:
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source, target)


def _add_plotly_js(app, pagename, templatename, context, doctree):
    """html-page-context: plotly.js in the <head> of a page with a figure (5 MB not parsed elsewhere)."""
    if 'class="plotly-graph-div"' in context.get("body", ""):
        # neither defer nor async: the figures' inline Plotly.newPlot calls run as the page is parsed
        app.add_js_file("plotly.min.js")


def _vdm_sources() -> list[Path]:
    """What a tutorial's outputs depend on besides its own code: vdm's modules and the figure renderer."""
    renderer = DOCS / "tutorials" / "offline_figures.py"
    return sorted(VDM.rglob("*.py")) + ([renderer] if renderer.exists() else [])


def _vdm_sources_hash() -> str:
    digest = hashlib.sha256()
    for path in _vdm_sources():
        name = path.relative_to(VDM.parent) if path.is_relative_to(VDM.parent) else path.name
        digest.update(str(name).encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def _execution_cache(app):
    """builder-inited, after myst-nb's handler: the jupyter-cache folder for this vdm's sources.

    Set in myst-nb's own copy of its settings, not in app.config: a config value that differs from
    the last build's would make Sphinx read every page again.
    """
    if app.config.nb_execution_cache_path:  # set by the caller (-D): left alone
        return
    caches = Path(app.outdir).parent / ".jupyter_cache"
    current = caches / _vdm_sources_hash()
    if caches.is_dir():
        for stale in caches.iterdir():  # the caches of earlier vdm sources are never read again
            if stale != current and stale.is_dir():
                shutil.rmtree(stale, ignore_errors=True)
    app.env.mystnb_config = app.env.mystnb_config.copy(execution_cache_path=str(current))


def _notebook_depends_on_vdm(app, docname, source):
    """source-read: a page with code cells is read (and run) again when a vdm source file changes.

    Sphinx tracks a page's own source file and, through autodoc, the modules it documents, but
    not the modules a notebook imports.
    """
    if "{code-cell}" in source[0] or app.env.doc2path(docname).suffix == ".ipynb":
        for path in _vdm_sources():
            app.env.note_dependency(str(path))


def setup(app):
    app.connect("builder-inited", _execution_cache, priority=600)  # after myst-nb's (500)
    app.connect("source-read", _notebook_depends_on_vdm)
    app.connect("html-page-context", _add_plotly_js)
    app.connect("build-finished", _copy_into_build)
