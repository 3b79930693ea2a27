"""The documentation site (docs/, Sphinx): built once for this module with warnings as errors and the
tutorials executed, as ``make docs`` builds it; then checked: every public name documented in the API
reference, every internal link and anchor resolving, nothing loaded from another host, every tutorial
page showing its executed output."""

from __future__ import annotations

import importlib
import inspect
import re
import subprocess
import sys
import zlib
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
#: The modules whose public names (``__all__``) the API reference must document (the docs issue).
MODULES = ("vdm", "vdm.ride", "vdm.roads", "vdm.coherence", "vdm.family", "vdm.active", "vdm.plots", "vdm.app")
TUTORIALS = sorted(p for p in (DOCS / "tutorials").glob("*.md") if p.name != "index.md")


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    """The built site: ``sphinx-build -W --keep-going`` of docs/ into a tmp dir (fresh execution cache)."""
    out = tmp_path_factory.mktemp("docs").resolve()
    html = out / "html"
    command = [sys.executable, "-m", "sphinx", "-b", "html", "-W", "--keep-going", "-q"]
    command += ["-d", str(out / "doctrees"), str(DOCS), str(html)]
    build = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=1200)
    assert build.returncode == 0, f"sphinx-build failed (every warning is an error):\n{build.stderr[-20000:]}"
    return html


class _Page(HTMLParser):
    """What the checks need of one built page: its ids, links, loaded resources and inline scripts."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.ids: set[str] = set()
        self.links: list[str] = []  # <a href>
        self.resources: list[tuple[str, str]] = []  # (tag, URL) of what the browser loads
        self.scripts: list[str] = []  # inline <script> bodies
        self.outputs: list[str] = []  # the text of each executed cell's output (MyST-NB's div.cell_output)
        self._in_script = False
        self._divs = 0  # depth of open <div>s
        self._output_depth = None  # the depth of the cell_output div being read

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        for key in ("id", "name") if tag == "a" else ("id",):
            if attrs.get(key):
                self.ids.add(attrs[key])
        if tag == "a" and attrs.get("href") is not None:
            self.links.append(attrs["href"])
        for attribute in {"script": ("src",), "link": ("href",), "img": ("src", "srcset"), "iframe": ("src",),
                          "source": ("src", "srcset"), "video": ("src", "poster"), "audio": ("src",),
                          "embed": ("src",), "object": ("data",)}.get(tag, ()):  # fmt: skip
            if attrs.get(attribute):
                for url in attrs[attribute].split(",") if attribute == "srcset" else [attrs[attribute]]:
                    self.resources.append((tag, url.strip().split(" ")[0]))
        self._in_script = tag == "script" and not attrs.get("src")
        if self._in_script:
            self.scripts.append("")
        if tag == "div":
            self._divs += 1
            if self._output_depth is None and "cell_output" in (attrs.get("class") or "").split():
                self._output_depth = self._divs
                self.outputs.append("")

    def handle_endtag(self, tag):
        if tag == "script":
            self._in_script = False
        if tag == "div":
            if self._divs == self._output_depth:
                self._output_depth = None
            self._divs -= 1

    def handle_data(self, data):
        if self._in_script:
            self.scripts[-1] += data
        if self._output_depth is not None:
            self.outputs[-1] += data


def _pages(site: Path) -> dict[Path, _Page]:
    pages = {}
    for path in sorted(site.rglob("*.html")):
        if path.relative_to(site).parts[0] == "_static":  # the theme's template fragments, not pages
            continue
        page = _Page()
        page.feed(path.read_text(encoding="utf-8"))
        pages[path] = page
    return pages


@pytest.fixture(scope="module")
def pages(site) -> dict[Path, _Page]:
    return _pages(site)


def _inventory(site: Path) -> dict[str, str]:
    """objects.inv: documented name -> its role (``py:function``, ``py:class``, ...)."""
    data = (site / "objects.inv").read_bytes()
    header_end = 0
    for _ in range(4):  # four header lines, then the zlib-compressed entries
        header_end = data.index(b"\n", header_end) + 1
    entries = {}
    for line in zlib.decompress(data[header_end:]).decode().splitlines():
        match = re.match(r"(.+?)\s+(\S+:\S+)\s+-?\d+\s+(\S*)\s+(.*)", line)
        if match:
            entries.setdefault(match.group(1), match.group(2))
    return entries


def _public_names() -> list[tuple[str, object]]:
    """Every public name of MODULES and of the submodules they export (vdm.presets), with its object."""
    names, queue, seen = [], list(MODULES), set()
    while queue:
        module_name = queue.pop(0)
        if module_name in seen:
            continue
        seen.add(module_name)
        module = importlib.import_module(module_name)
        for public in module.__all__:
            obj = getattr(module, public)
            names.append((f"{module_name}.{public}", obj))
            if inspect.ismodule(obj):
                queue.append(obj.__name__)
    return names


def test_every_public_name_is_documented_in_the_api_reference(site):
    inventory = _inventory(site)
    reference = "".join(p.read_text(encoding="utf-8") for p in sorted((site / "api").glob("*.html")))
    missing, undocumented = [], []
    for name, obj in _public_names():
        role = inventory.get(name)
        if role is None or not role.startswith("py:"):
            missing.append(name)
            continue
        if inspect.ismodule(obj):
            if f'id="module-{name}"' not in reference:
                missing.append(name)
            continue
        # the entry <dt id="NAME"> and its description <dd>, which must say something
        entry = re.search(rf'<dt class="sig[^"]*" id="{re.escape(name)}">.*?</dt>\s*<dd>(.*?)</dd>', reference, re.S)
        if entry is None:
            missing.append(name)
        elif not re.sub(r"<[^>]+>|\s", "", entry.group(1)):
            undocumented.append(name)
    assert not missing, f"public names not in the API reference (docs/api): {missing}"
    assert not undocumented, f"public names documented without any text (no docstring or #: comment?): {undocumented}"


def test_the_api_reference_has_a_page_per_module(site):
    for module in MODULES:
        assert (site / "api" / f"{module}.html").exists(), module


def test_every_internal_link_resolves(site, pages):
    broken = []
    for path, page in pages.items():
        for href in page.links:
            url = urlsplit(href)
            if url.scheme or url.netloc or href == "#":
                continue  # another site (http, mailto), or the top of this page
            target = (path.parent / unquote(url.path)).resolve() if url.path else path
            if target.is_dir():
                target = target / "index.html"
            if not target.is_file() or not target.is_relative_to(site):
                broken.append(f"{path.relative_to(site)}: {href} (no such file)")
            elif url.fragment and target in pages and unquote(url.fragment) not in pages[target].ids:
                broken.append(f"{path.relative_to(site)}: {href} (no such anchor)")
    assert not broken, "broken internal links:\n" + "\n".join(broken)


def test_nothing_is_loaded_from_another_host(site, pages):
    """Offline when read: scripts, stylesheets, images, fonts all come from the site itself."""
    remote, missing = [], []
    for path, page in pages.items():
        where = path.relative_to(site)
        for tag, url in page.resources:
            parts = urlsplit(url)
            if parts.scheme in ("http", "https") or url.startswith("//"):
                remote.append(f"{where}: <{tag}> {url}")
            elif not parts.scheme and parts.path and not (path.parent / unquote(parts.path)).resolve().exists():
                missing.append(f"{where}: <{tag}> {url}")
        for script in page.scripts:  # e.g. import "https://cdn..." in an inline module script
            remote += [f"{where}: inline script loads {u}" for u in re.findall(r"https?://[^\s\"'`]+\.m?js\b", script)]
    for css in site.rglob("*.css"):
        for url in re.findall(r"(?:url\(|@import)\s*[\"']?((?:https?:)?//[^\"')\s]+)", css.read_text(encoding="utf-8")):
            remote.append(f"{css.relative_to(site)}: {url}")
    assert not remote, "the site must not load anything from another host:\n" + "\n".join(remote)
    assert not missing, "resources the pages load but the site lacks:\n" + "\n".join(missing)


def test_mathjax_and_plotly_are_served_by_the_site(site, pages):
    """MathJax on the pages with equations, plotly.js on those with a figure (and only there: 5 MB)."""
    for path, page in pages.items():
        html = path.read_text(encoding="utf-8")
        loaded = [urlsplit(url).path for tag, url in page.resources if tag == "script"]
        if 'class="math' in html:
            assert any(u.endswith("_static/mathjax/tex-mml-chtml.js") for u in loaded), path.relative_to(site)
        has_figure = 'class="plotly-graph-div"' in html
        assert any(u.endswith("_static/plotly.min.js") for u in loaded) == has_figure, path.relative_to(site)
    assert (site / "_static" / "mathjax" / "tex-mml-chtml.js").is_file()
    assert list((site / "_static" / "mathjax" / "output" / "chtml" / "fonts" / "woff-v2").glob("*.woff"))


@pytest.mark.skipif(not TUTORIALS, reason="no tutorial in docs/tutorials yet")
@pytest.mark.parametrize("source", TUTORIALS, ids=lambda p: p.stem)
def test_tutorial_pages_show_executed_output(site, pages, source):
    text = source.read_text(encoding="utf-8")
    assert "{code-cell}" in text, "a tutorial is an executed notebook: it has code cells"
    path = site / "tutorials" / f"{source.stem}.html"
    assert path in pages, "the tutorial has no page (is it in a toctree?)"
    assert any(output.strip() for output in pages[path].outputs), "no executed cell output on the page"
    if re.search(r"\bvdm\.plots\b|\bplotly\b", text):
        html = path.read_text(encoding="utf-8")
        assert 'class="plotly-graph-div"' in html and "Plotly.newPlot" in html, "a tutorial that plots shows a figure"
