"""``swivel view MODEL``: open the viewer for a model, starting a local server when none answers on the port."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
import urllib.error
import urllib.request
import webbrowser
from typing import Any
from urllib.parse import quote

from swivel.errors import SwivelError

#: A cold start compiles the kernels (about a minute on a new machine; longer on a busy one).
START_TIMEOUT = 300.0
#: The first /openapi.json of a server builds the document (a second or more on a busy machine).
OPENAPI_TIMEOUT = 15.0


class ViewerLaunchError(SwivelError):
    """The viewer could not be opened (the port is taken by something else, or the server did not start)."""


def viewer_url(base: str, model: str | dict[str, Any]) -> str:
    """The page for ``model``: a built-in id as ``?model=``, a JSON model in the fragment (never sent to a server)."""
    if isinstance(model, str):
        return f"{base}/viewer?model={quote(model)}"
    return f"{base}/viewer#model={quote(json.dumps(model, separators=(',', ':')))}"


def _get_json(url: str, timeout: float = 2.0) -> Any:
    with urllib.request.urlopen(url, timeout=timeout) as response:
        return json.loads(response.read())


def running_swivel(base: str) -> bool | None:
    """True: a Swivel server with the viewer answers at ``base``; False: nothing listens; None: something else."""
    try:
        spec = _get_json(f"{base}/openapi.json", timeout=OPENAPI_TIMEOUT)
    except urllib.error.HTTPError:
        return None
    except urllib.error.URLError as exc:
        if isinstance(exc.reason, ConnectionRefusedError):
            return False
        raise ViewerLaunchError(f"{base} did not answer: {exc.reason}") from exc
    except TimeoutError as exc:
        raise ViewerLaunchError(f"{base} did not answer within {OPENAPI_TIMEOUT:.0f} s") from exc
    except (OSError, ValueError):
        return None
    return bool(spec.get("info", {}).get("title") == "Swivel" and "/v1/fk/frames" in spec.get("paths", {})) or None


def _wait_ready(base: str, server: subprocess.Popen[bytes]) -> None:
    deadline = time.monotonic() + START_TIMEOUT
    while time.monotonic() < deadline:
        if server.poll() is not None:
            raise ViewerLaunchError(f"the server exited with status {server.returncode} (see its output above)")
        try:
            if _get_json(f"{base}/readyz").get("status") == "ready":
                return
        except (OSError, ValueError):
            pass
        time.sleep(0.25)
    server.terminate()
    raise ViewerLaunchError(f"the server did not get ready within {START_TIMEOUT:.0f} s")


def _open(url: str, browser: bool) -> None:
    print(f"viewer: {url}", flush=True)
    if browser and not webbrowser.open(url):
        print("(no browser found here: open that address in one)", flush=True)


def _interrupt(signum: int, frame: object) -> None:
    raise KeyboardInterrupt


def view(model: str | dict[str, Any], host: str, port: int, browser: bool = True) -> int:
    """Open the viewer; start ``swivel serve`` on host:port first when nothing answers there (then serve until
    interrupted). Returns the exit status."""
    base = f"http://{host}:{port}"
    found = running_swivel(base)
    if found:
        _open(viewer_url(base, model), browser)
        return 0
    if found is None:
        raise ViewerLaunchError(f"{base} answers but is not a Swivel server with the viewer; choose another --port")
    print(f"starting a Swivel server on {base} (Ctrl-C stops it) ...", flush=True)
    command = [sys.executable, "-m", "swivel.cli", "serve", "--host", host, "--port", str(port)]
    server = subprocess.Popen(command)
    signal.signal(signal.SIGTERM, _interrupt)  # a terminated `swivel view` stops its server too
    try:
        _wait_ready(base, server)
        _open(viewer_url(base, model), browser)
        return server.wait()
    except KeyboardInterrupt:
        return 0
    finally:
        if server.poll() is None:
            server.terminate()
            server.wait(timeout=30)
