"""``python -m vdm serve``: the dashboard notebook under Voila, configured for shared, offline use."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

#: The dashboard notebook, relative to the project root.
NOTEBOOK = Path(__file__).resolve().parent.parent / "notebooks" / "dashboard.ipynb"

#: Folder holding ``voila/templates/vdm`` (added to JUPYTER_PATH).
TEMPLATE_ROOT = Path(__file__).resolve().parent / "app" / "share"

#: Kernels idle this long are shut down [s]: Voila 0.5 cannot shut a kernel down
#: when its page closes (403 on its own shutdown call), so culling does it.
CULL_IDLE_SECONDS = 600


def voila_command(port: int = 8866, host: str = "localhost", notebook: Path = NOTEBOOK, open_browser: bool = False) -> list[str]:
    """The Voila command line: read-only, no sources, no tracebacks, offline template, culling."""
    return [
        sys.executable, "-m", "voila", str(notebook),
        f"--port={port}",
        f"--Voila.ip={host}",
        "--no-browser" if not open_browser else "--Voila.open_browser=True",
        "--template=vdm",
        "--VoilaConfiguration.show_tracebacks=False",
        "--VoilaConfiguration.strip_sources=True",
        "--VoilaConfiguration.file_allowlist=^$",  # one pattern matching no file: nothing served from disk
        f"--MappingKernelManager.cull_idle_timeout={CULL_IDLE_SECONDS}",
        "--MappingKernelManager.cull_interval=60",
        "--MappingKernelManager.cull_connected=False",
    ]


def voila_environment() -> dict[str, str]:
    """The environment for Voila: our template folder first on JUPYTER_PATH."""
    env = dict(os.environ)
    env["JUPYTER_PATH"] = os.pathsep.join([str(TEMPLATE_ROOT), *filter(None, [env.get("JUPYTER_PATH")])])
    return env


def serve(port: int = 8866, host: str = "localhost", open_browser: bool = False) -> int:
    """Run Voila on the dashboard until interrupted; returns its exit status."""
    if not NOTEBOOK.exists():
        print(f"vdm serve: the dashboard notebook is missing: {NOTEBOOK}", file=sys.stderr)
        return 2
    print(f"vdm: serving the dashboard at http://{host}:{port}/ (Ctrl-C to stop)", flush=True)
    try:
        return subprocess.call(voila_command(port, host, open_browser=open_browser), env=voila_environment(), stdin=subprocess.DEVNULL)
    except KeyboardInterrupt:
        return 0
