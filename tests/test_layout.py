"""Structure the project promises: the core knows nothing of HTTP; Dockerfile and Makefile agree."""

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CORE = ["kinematics", "models", "motion", "solvers", "trajectories", "anatomy", "osim"]
HTTP_MODULES = ("fastapi", "starlette", "uvicorn", "pydantic", "swivel.api", "swivel.service")


def _imports(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


def test_core_imports_nothing_from_the_http_layer():
    for package in CORE:
        for path in (ROOT / "swivel" / package).rglob("*.py"):
            bad = {n for n in _imports(path) if n.startswith(HTTP_MODULES)}
            assert not bad, f"{path.relative_to(ROOT)} imports {bad}"


def test_design_card_parts_are_top_level():
    for part in ("swivel/service", "swivel/solvers", "swivel/trajectories", "swivel/api", "tests", "Dockerfile"):
        assert (ROOT / part).exists(), part


def test_dockerfile_installs_and_starts_like_the_makefile():
    dockerfile = (ROOT / "Dockerfile").read_text()
    makefile = (ROOT / "Makefile").read_text()
    install = re.search(r"^INSTALL_RUNTIME\s*:?=\s*(.+)$", makefile, re.M).group(1).strip()
    assert install in dockerfile, "Dockerfile must install with the Makefile's INSTALL_RUNTIME command"
    assert "constraints.txt" in install
    serve = re.search(r"^serve:.*\n\t(.+)$", makefile, re.M).group(1)
    assert "swivel serve" in serve
    cmd = re.search(r"^CMD\s+(\[.+\])$", dockerfile, re.M).group(1)
    assert cmd == '["swivel", "serve", "--host", "0.0.0.0", "--port", "8000"]'
    assert re.search(r"^USER\s+(?!root)\w+", dockerfile, re.M) and "HEALTHCHECK" in dockerfile
    assert "EXPOSE 8000" in dockerfile
