"""The ipywidgets dashboard (needs the ``app`` extra): ``vdm.app.build().show()``."""

from . import link  # noqa: F401 - vdm.app.link, used by the dashboard notebook
from .dashboard import Dashboard, build
from .session import Session

__all__ = ["Dashboard", "Session", "build"]
