"""Structure the project promises: the core knows nothing of HTTP; Dockerfile and Makefile agree."""

import ast
import importlib
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SWIVEL = ROOT / "swivel"
CORE = ["kinematics", "models", "motion", "solvers", "trajectories", "anatomy", "osim", "maps"]
HTTP_MODULES = ("fastapi", "starlette", "uvicorn", "pydantic", "swivel.api", "swivel.service")
#: The use-case layer: what the API and the CLI translate to (plan_spec reads a plan spec, plan_answer shapes
#: the answer both the trajectory endpoints and ``swivel plan`` give).
USE_CASES = ("ik", "warm", "plan", "plan_spec", "plan_answer", "motion_answers")
#: The command line: cli.py, cli_io.py and one module per command group.
CLI = sorted(p.stem for p in SWIVEL.glob("*cli*.py"))

#: The layout section of the README as rules: a package may import swivel.X only for X in its set (beside
#: itself). Lower layers first: errors and deadline < kinematics < models < solvers < the feature packages
#: (trajectories, anatomy, osim, maps, motion) < the use cases < the API and the CLI < the service.
BASE = {"swivel.errors", "swivel.deadline", "swivel._numba_cache"}
ALLOWED = {
    "kinematics": BASE,
    "models": BASE | {"swivel.kinematics"},
    "solvers": BASE | {"swivel.kinematics", "swivel.models"},
    "trajectories": BASE | {"swivel.kinematics", "swivel.models", "swivel.solvers"},
    "anatomy": BASE | {"swivel.kinematics", "swivel.models", "swivel.solvers"},
    "osim": BASE | {"swivel.kinematics", "swivel.models", "swivel.solvers", "swivel.anatomy", "swivel.trajectories"},
    # maps: and the root package for its __version__, written into each store
    "maps": BASE | {"swivel", "swivel.kinematics", "swivel.models", "swivel.solvers", "swivel.plots"},
    "motion": BASE | {"swivel.kinematics"},
}


def _imports(path: Path, skip_functions: frozenset[str] | set[str] = frozenset()) -> set[str]:
    """Every module ``path`` imports, at the top or inside functions (except those named in
    ``skip_functions``); relative imports are not used in swivel."""
    names: set[str] = set()

    def visit(node: ast.AST) -> None:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.name in skip_functions:
            return
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
        for child in ast.iter_child_nodes(node):
            visit(child)

    visit(ast.parse(path.read_text()))
    return names


def _swivel_imports(path: Path, skip_functions: frozenset[str] | set[str] = frozenset()) -> set[str]:
    return {n for n in _imports(path, skip_functions) if n == "swivel" or n.startswith("swivel.")}


def _top_package(name: str) -> str:
    return ".".join(name.split(".")[:2])


def test_imports_finds_nested_imports_and_skips_only_the_named_functions(tmp_path):
    source = tmp_path / "m.py"
    source.write_text("import a\ndef f():\n    from b import c\ndef g():\n    import d\n")
    assert _imports(source) == {"a", "b", "d"}
    assert _imports(source, {"g"}) == {"a", "b"}


def test_core_imports_nothing_from_the_http_layer():
    for package in CORE:
        for path in (SWIVEL / package).rglob("*.py"):
            bad = {n for n in _imports(path) if n.startswith(HTTP_MODULES)}
            assert not bad, f"{path.relative_to(ROOT)} imports {bad}"


def test_each_core_package_imports_only_the_layers_below_it():
    for package, allowed in ALLOWED.items():
        own = f"swivel.{package}"
        for path in (SWIVEL / package).rglob("*.py"):
            bad = {n for n in _swivel_imports(path) if _top_package(n) not in allowed | {own}}
            assert not bad, f"{path.relative_to(ROOT)} imports {sorted(bad)} (allowed: {sorted(allowed)})"


def test_kinematics_never_imports_solvers_and_solvers_never_trajectories():
    # The two rules the review named, spelled out (the table above implies them).
    assert "swivel.solvers" not in ALLOWED["kinematics"] and "swivel.trajectories" not in ALLOWED["solvers"]


def test_use_cases_know_no_http_and_no_command_line():
    for name in USE_CASES:
        path = SWIVEL / f"{name}.py"
        if path.exists():
            bad = {n for n in _imports(path) if n.startswith((*HTTP_MODULES, "swivel.cli", "argparse"))}
            assert not bad, f"swivel/{name}.py imports {bad}"


def test_the_cli_never_imports_the_http_api():
    assert {"cli", "cli_io", "ik_cli", "numeric_cli", "anatomy_cli", "motion_cli", "maps_cli"} <= set(CLI)
    for name in CLI:
        bad = {n for n in _swivel_imports(SWIVEL / f"{name}.py") if n.startswith("swivel.api")}
        assert not bad, f"swivel/{name}.py imports {bad}"


def test_cli_modules_import_no_private_names_of_each_other():
    for name in CLI:
        for node in ast.walk(ast.parse((SWIVEL / f"{name}.py").read_text())):
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("swivel.") and "cli" in node.module:
                private = [a.name for a in node.names if a.name.startswith("_")]
                assert not private, f"swivel/{name}.py imports private {private} from {node.module}"


def test_the_api_imports_no_kernel_and_no_command_line():
    for path in (SWIVEL / "api").glob("*.py"):
        bad = {n for n in _swivel_imports(path) if n.endswith("_kernel") or "cli" in n.rsplit(".", 1)[-1]}
        assert not bad, f"{path.relative_to(ROOT)} imports {bad}"


def test_nothing_below_the_outer_layers_imports_them():
    outer = ("swivel.api", "swivel.service", "swivel.cli", *(f"swivel.{n}" for n in (*CLI, *USE_CASES)))
    for package in CORE:
        for path in (SWIVEL / package).rglob("*.py"):
            bad = {n for n in _swivel_imports(path) if n.startswith(outer)}
            assert not bad, f"{path.relative_to(ROOT)} imports {bad}"


def _outer_modules() -> list[Path]:
    """The modules of the outer layers (API, service, CLI, use cases), held to the size rules."""
    paths = [*(SWIVEL / "api").glob("*.py"), *(SWIVEL / "service").glob("*.py")]
    paths += [SWIVEL / f"{name}.py" for name in (*CLI, *USE_CASES) if (SWIVEL / f"{name}.py").exists()]
    return sorted(paths)


def test_outer_modules_stay_under_400_lines_and_their_functions_under_80():
    for path in _outer_modules():
        source = path.read_text()
        assert len(source.splitlines()) <= 400, f"{path.relative_to(ROOT)}: {len(source.splitlines())} lines"
        for node in ast.walk(ast.parse(source)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                length = node.end_lineno - node.lineno + 1
                assert length <= 80, f"{path.relative_to(ROOT)}:{node.lineno} {node.name} is {length} lines"


def test_swivel_exports_resolve_lazily_to_the_names_they_promise():
    import swivel

    assert sorted(swivel.__all__) == sorted(swivel._EXPORTS)
    for name, module in swivel._EXPORTS.items():
        assert getattr(swivel, name) is getattr(importlib.import_module(module), name), name


def test_swivel_import_loads_no_kernel():
    # A fresh interpreter: ``import swivel`` and the CLI's parser must not load numba (start-up time).
    code = "import sys, swivel, swivel.cli; swivel.cli.build_parser(); print('numba' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=120)
    assert out.stdout.strip() == "False", out.stderr


def test_the_design_parts_are_where_the_readme_says():
    layout = (ROOT / "README.md").read_text().split("## Layout", 1)[1]
    for folder in re.findall(r"`swivel/([a-z_]+)/`", layout):
        assert (SWIVEL / folder / "__init__.py").exists(), f"README names swivel/{folder}/, which is no package"
    for module in re.findall(r"`swivel/([a-z_]+)\.py`", layout):
        assert (SWIVEL / f"{module}.py").exists(), f"README names swivel/{module}.py, which does not exist"
    for package in (*CORE, "api", "service"):
        assert f"swivel/{package}/" in layout, f"the README's layout does not describe swivel/{package}/"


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
