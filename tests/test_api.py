"""The HTTP API served by uvicorn: contracts of every route and a problem answer for every kind of bad input."""

import math

import numpy as np
import pytest

from swivel import forward_kinematics, load_model
from tests.conftest import assert_problem

ARM_Q = [0.3, 1.1, 0.4, 1.3, 0.2, 0.3, 0.1]


def _target():
    fk = forward_kinematics(load_model("human-arm-left"), np.array(ARM_Q))
    return fk.pose[0].tolist(), float(fk.phi[0])


def test_healthz(client):
    assert client.get("/healthz").json() == {"status": "ok"}


def test_models_list_and_detail(client):
    models = client.get("/v1/models").json()["models"]
    assert {m["id"] for m in models} == {
        "human-arm-left",
        "human-arm-right",
        "human-arm-seed",
        "kuka-iiwa7",
        "kuka-iiwa14",
    }
    assert all(m["dof"] == 7 and m["srs"] for m in models)
    detail = client.get("/v1/models/human-arm-left").json()
    assert [j["name"] for j in detail["joints"]][3] == "elbow_flexion"
    assert detail["joints"][3]["lower"] == 0.0 and detail["joints"][3]["upper"] == pytest.approx(math.radians(150))
    assert_problem(client.get("/v1/models/nope"), 404, "unknown-model")


def test_fk_contract(client):
    body = client.post("/v1/fk", json={"model": "human-arm-left", "q": ARM_Q}).json()
    assert set(body) == {"pose", "points", "phi", "phi_reference", "within_limits", "outside", "hint"}
    assert body["within_limits"] == (body["outside"] == [])
    assert len(body["pose"]["matrix"]) == 4 and len(body["pose"]["quaternion"]) == 4
    assert set(body["points"]) == {"shoulder", "elbow", "wrist", "hand"}
    np.testing.assert_allclose(body["points"]["hand"], np.array(body["pose"]["matrix"])[:3, 3])
    straight = client.post("/v1/fk", json={"model": "kuka-iiwa14", "q": [0] * 7}).json()
    assert straight["phi"] is None


def test_ik_contract_roundtrip(client):
    matrix, phi = _target()
    body = client.post("/v1/ik", json={"model": "human-arm-left", "pose": {"matrix": matrix}, "phi": phi}).json()
    assert body["solutions"], body
    for solution in body["solutions"]:
        assert set(solution) == {
            "q",
            "limit_margin",
            "phi",
            "branch",
            "within_limits",
            "position_error",
            "orientation_error",
            "singular",
        }
        assert solution["within_limits"] and solution["position_error"] < 1e-9
    assert any(np.allclose(s["q"], ARM_Q, atol=1e-9) for s in body["solutions"])
    everything = client.post(
        "/v1/ik", json={"model": "human-arm-left", "pose": {"matrix": matrix}, "phi": phi, "respect_limits": False}
    ).json()
    assert len(everything["solutions"]) == 8
    branches = {(s["branch"]["shoulder"], s["branch"]["elbow"], s["branch"]["wrist"]) for s in everything["solutions"]}
    assert len(branches) == 8


def test_ik_position_quaternion_and_model_overrides(client):
    model = load_model({"id": "human-arm-right", "height": 1.65})
    fk = forward_kinematics(model, np.array(ARM_Q) * [-1, 1, -1, 1, -1, 1, -1])
    from swivel.kinematics.rotations import matrix_to_quaternion

    request = {
        "model": {"id": "human-arm-right", "height": 1.65},
        "pose": {"position": fk.hand[0].tolist(), "quaternion": matrix_to_quaternion(fk.pose[0, :3, :3]).tolist()},
        "phi": float(fk.phi[0]),
    }
    body = client.post("/v1/ik", json=request).json()
    assert any(s["position_error"] < 1e-9 and s["within_limits"] for s in body["solutions"])


def test_inline_model(client):
    kuka = load_model("kuka-iiwa14")
    joints = [
        {"name": j.name, "a": j.a, "alpha": j.alpha, "d": j.d, "lower": j.lower, "upper": j.upper} for j in kuka.joints
    ]
    inline = {"name": "copy", "dh_convention": "standard", "joints": joints, "tool": {"matrix": kuka.tool.tolist()}}
    a = client.post("/v1/fk", json={"model": inline, "q": ARM_Q}).json()
    b = client.post("/v1/fk", json={"model": "kuka-iiwa14", "q": ARM_Q}).json()
    np.testing.assert_allclose(a["pose"]["matrix"], b["pose"]["matrix"], atol=1e-15)


def test_empty_solution_list_is_not_an_error(client):
    matrix, _ = _target()
    response = client.post("/v1/ik", json={"model": "human-arm-left", "pose": {"matrix": matrix}, "phi": 0.0})
    assert response.status_code == 200
    assert all(s["within_limits"] for s in response.json()["solutions"])


IDENTITY = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.1], [0, 0, 0, 1]]
FAR = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 1e308], [0, 0, 0, 1]]
SEVEN = [{"name": f"j{i}", "alpha": 1.5707963267948966 * (i % 2)} for i in range(7)]


@pytest.mark.parametrize(
    ("body", "status", "kind", "fragment"),
    [
        ({"model": "nope", "q": [0] * 7}, 404, "unknown-model", "built-in models are"),
        ({"model": "human-arm-left", "q": [0] * 6}, 422, "validation", "q"),
        ({"model": "human-arm-left"}, 422, "validation", "q: Field required"),
        ({"model": "human-arm-left", "q": [0] * 7, "extra": 1}, 422, "validation", "extra"),
        ({"model": {"id": "kuka-iiwa14", "height": 1.8}, "q": [0] * 7}, 422, "invalid-model", "human arms only"),
        ({"model": {"id": "human-arm-left", "limits": [[1, 0]] * 7}, "q": [0] * 7}, 422, "invalid-model", "admit"),
        ({"model": {"name": "x", "dh_convention": "dh", "joints": []}, "q": [0] * 7}, 422, "validation", "model"),
        # Lengths beyond any arm would overflow FK to inf (found by `make fuzz`: a 200 answer with nulls).
        (
            {"model": {"dh_convention": "modified", "joints": [*SEVEN[:6], {"name": "j6", "d": 1e308}]}, "q": [0] * 7},
            422,
            "validation",
            "less than or equal to 1000",
        ),
        (
            {
                "model": {"dh_convention": "modified", "joints": [{**j, "theta_offset": 1e308} for j in SEVEN]},
                "q": [1e308] * 7,
            },
            422,
            "invalid-model",
            "|theta_offset| = 1e+308 rad exceeds 1000 rad",
        ),
        (
            {"model": {"id": "kuka-iiwa14", "limits": [[1e300, 1e300]] * 7}, "q": [0] * 7},
            422,
            "invalid-model",
            "1000 in size",
        ),
        (
            {"model": {"dh_convention": "modified", "joints": SEVEN, "base": {"matrix": FAR}}, "q": [0] * 7},
            422,
            "invalid-model",
            "base position [0.0, 0.0, 1e+308] m is beyond 1e+07 m",
        ),
    ],
)
def test_fk_errors(client, body, status, kind, fragment):
    assert fragment in assert_problem(client.post("/v1/fk", json=body), status, kind)["detail"]


@pytest.mark.parametrize(
    ("pose", "phi", "status", "kind", "fragment"),
    [
        (
            {"matrix": [[1, 0.2, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.1], [0, 0, 0, 1]]},
            0,
            422,
            "validation",
            "not orthonormal",
        ),
        ({"matrix": IDENTITY[:3]}, 0, 422, "validation", "matrix"),
        ({"position": [0, 0, 0.1], "quaternion": [2, 0, 0, 0]}, 0, 422, "validation", "unit quaternion"),
        ({"position": [0, 0], "quaternion": [1, 0, 0, 0]}, 0, 422, "validation", "position"),
        ({"position": [3, 0, 0], "quaternion": [1, 0, 0, 0]}, 0, 422, "unreachable", "m outside the reachable"),
        ({"position": [1e308, 0, 0], "quaternion": [1, 0, 0, 0]}, 0, 422, "validation", "beyond 1e+07 m"),  # was a 500
        ({"matrix": [[1, 0, 0, -2e7], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}, None, 422, "validation", "beyond"),
        ({"matrix": IDENTITY}, "x", 422, "validation", "phi"),
    ],
)
def test_ik_errors(client, pose, phi, status, kind, fragment):
    response = client.post("/v1/ik", json={"model": "human-arm-left", "pose": pose, "phi": phi})
    body = assert_problem(response, status, kind)
    assert fragment in body["detail"]
    if kind == "unreachable":
        # wrist centre = p - hand * z_hand = (3, 0, -0.0961); reach = upper arm + forearm = 0.5840 m
        assert body["distance"] == pytest.approx(math.hypot(3, 0.0961) - 0.5840, abs=2e-4)


@pytest.mark.parametrize("token", ["NaN", "Infinity", "-Infinity"])
def test_non_finite_numbers_are_invalid(client, token):
    raw = '{"model": "human-arm-left", "pose": {"position": [%s, 0, 0], "quaternion": [1, 0, 0, 0]}, "phi": 0}'
    response = client.post("/v1/ik", content=raw % token, headers={"content-type": "application/json"})
    assert "finite" in assert_problem(response, 422, "validation")["detail"]


@pytest.mark.parametrize("body", [b'{"model": ', b'{"model": "\xff"}'], ids=["truncated", "not UTF-8"])
def test_malformed_json(client, body):
    response = client.post("/v1/fk", content=body, headers={"content-type": "application/json"})
    assert_problem(response, 400, "malformed-json")


def test_unknown_route_and_method(client):
    assert_problem(client.get("/v2/nothing"), 404, "not-found")
    assert_problem(client.get("/v1/ik"), 405, "method-not-allowed")


def test_problem_types_are_documented(client):
    body = client.get("/problems/unreachable").json()
    assert body["status"] == 422 and body["description"]
    assert_problem(client.get("/problems/no-such-kind"), 404, "not-found")


def test_openapi_documents_the_routes(client):
    spec = client.get("/openapi.json").json()
    for path in ("/v1/fk", "/v1/ik", "/v1/models", "/v1/models/{model_id}", "/healthz"):
        assert path in spec["paths"]
    assert "422" in spec["paths"]["/v1/ik"]["post"]["responses"]


# ------------------------------------------------------------------------------ phi optimised (redundancy)
def test_ik_without_phi_returns_the_best_and_the_feasible_sets(client):
    matrix, _ = _target()
    body = client.post("/v1/ik", json={"model": "human-arm-left", "pose": {"matrix": matrix}}).json()
    assert len(body["feasible_phi"]) == 8
    best = body["solutions"][0]
    assert best["within_limits"] and best["position_error"] < 1e-9 and best["limit_margin"] >= 0
    intervals = next(f["intervals"] for f in body["feasible_phi"] if f["branch"] == best["branch"])
    assert any(lo - 1e-12 <= best["phi"] <= hi + 1e-12 for lo, hi in intervals)
    assert len({tuple(s["branch"].values()) for s in body["solutions"]}) == len(body["solutions"])


@pytest.mark.parametrize(
    "objective",
    [
        {"type": "max_margin"},
        {"type": "closest_phi", "phi": -2.0},
        {"type": "closest_q", "q": ARM_Q},
        {"type": "natural"},
        {"type": "weighted", "margin_weight": 1, "phi_weight": 0.2, "natural": True},
    ],
)
def test_ik_objectives(client, objective):
    matrix, _ = _target()
    response = client.post(
        "/v1/ik", json={"model": "human-arm-left", "pose": {"matrix": matrix}, "objective": objective}
    )
    assert response.status_code == 200, response.text
    best = response.json()["solutions"][0]
    assert best["within_limits"]
    if objective["type"] == "closest_q":
        np.testing.assert_allclose(best["q"], ARM_Q, atol=1e-6)


@pytest.mark.parametrize(
    ("objective", "fragment"),
    [
        ({"type": "closest_phi"}, "phi"),
        ({"type": "weighted"}, "positive weight"),
        ({"type": "nope"}, "objective"),
        ({"type": "closest_q", "q": [0] * 6}, "q"),
        # Extreme but finite values overflowed the cost (a 500 from the infeasible answer's inf members):
        ({"type": "closest_q", "q": [0] * 7, "joint_weights": [1e308] * 7}, "weights must be at most 1e+06"),
        ({"type": "weighted", "q_weight": 1e308, "q": [0] * 7}, "weights must be at most 1e+06"),
        ({"type": "closest_q", "q": [1e308] * 7}, "angles must be at most 1000 rad"),
        ({"type": "natural", "head": [1e308, 0, 0]}, "head must be 3 coordinates"),
    ],
)
def test_bad_objectives(client, objective, fragment):
    matrix, _ = _target()
    response = client.post(
        "/v1/ik", json={"model": "human-arm-left", "pose": {"matrix": matrix}, "objective": objective}
    )
    assert fragment in assert_problem(response, 422, "validation")["detail"]


def test_natural_needs_a_human_model_or_a_head(client):
    body = {
        "model": "kuka-iiwa14",
        "pose": {"position": [0.5, 0.1, 0.5], "quaternion": [0, 1, 0, 0]},
        "objective": {"type": "natural"},
    }
    assert "head" in assert_problem(client.post("/v1/ik", json=body), 422, "validation")["detail"]
    body["objective"]["head"] = [0.0, 0.0, 1.5]
    assert client.post("/v1/ik", json=body).status_code == 200


LIMITED_ELBOW = {
    "id": "human-arm-left",
    "limits": [[-0.7, 2.27], [0, 3.14], [-1.57, 2.79], [1.8, 2.6], [-1.4, 1.4], [-1.2, 1.4], [-0.5, 0.5]],
}


def test_infeasible_pose_names_the_blocking_joint(client):
    matrix, _ = _target()
    body = assert_problem(
        client.post("/v1/ik", json={"model": LIMITED_ELBOW, "pose": {"matrix": matrix}}), 422, "infeasible"
    )
    assert "joint 4 (elbow_flexion) limits exclude every phi on every branch" in body["detail"]
    assert len(body["closest"]["q"]) == 7 and body["closest"]["violation"] > 0


def test_batch_statuses_and_sequence(client):
    matrix, _ = _target()
    poses = [{"matrix": matrix}, {"position": [3, 0, 0], "quaternion": [1, 0, 0, 0]}]
    results = client.post("/v1/ik/batch", json={"model": "human-arm-left", "poses": poses}).json()["results"]
    assert [r["status"] for r in results] == ["ok", "unreachable"]
    assert results[0]["solution"]["within_limits"] and results[1]["solution"] is None and results[1]["detail"]
    infeasible = client.post("/v1/ik/batch", json={"model": LIMITED_ELBOW, "poses": poses[:1]}).json()
    assert infeasible["results"][0]["status"] == "infeasible"
    model = load_model("kuka-iiwa14")
    path = np.array(ARM_Q) + np.linspace(0, 0.5, 50)[:, None]
    poses = [{"matrix": m.tolist()} for m in forward_kinematics(model, path).pose]
    results = client.post("/v1/ik/batch", json={"model": "kuka-iiwa14", "poses": poses, "sequence": True}).json()
    q = np.array([r["solution"]["q"] for r in results["results"]])
    assert np.abs(np.diff(q, axis=0)).max() < 0.1


def test_batch_accepts_ten_thousand_poses(client):
    model = load_model("kuka-iiwa14")
    rng = np.random.default_rng(0)
    matrices = forward_kinematics(model, rng.uniform(model.lower, model.upper, (10_000, 7))).pose
    poses = [{"matrix": m.tolist()} for m in matrices]
    response = client.post("/v1/ik/batch", json={"model": "kuka-iiwa14", "poses": poses})
    assert response.status_code == 200
    assert all(r["status"] == "ok" for r in response.json()["results"])


def test_batch_names_a_bad_pose(client):
    matrix, _ = _target()
    bad = [[1, 0.3, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    response = client.post(
        "/v1/ik/batch", json={"model": "human-arm-left", "poses": [{"matrix": matrix}, {"matrix": bad}]}
    )
    assert "poses[1]" in assert_problem(response, 422, "validation")["detail"]


def test_sweep_json_and_plots(client):
    matrix, _ = _target()
    request = {"model": "human-arm-left", "pose": {"matrix": matrix}, "step": 0.05}
    body = client.post("/v1/ik/sweep", json=request).json()
    assert len(body["phi"]) == len(body["branches"][0]["q"]) == int(np.ceil(2 * np.pi / 0.05))
    assert body["joint_names"][5] == "wrist_flexion" and len(body["limits"]) == 7
    png = client.post("/v1/ik/sweep?format=png", json=request)
    assert png.headers["content-type"] == "image/png" and png.content[:8] == b"\x89PNG\r\n\x1a\n"
    svg = client.post("/v1/ik/sweep?format=svg", json=request)
    assert svg.headers["content-type"].startswith("image/svg+xml") and b"<svg" in svg.content[:500]
    assert_problem(client.post("/v1/ik/sweep?format=gif", json=request), 422, "validation")
    assert_problem(client.post("/v1/ik/sweep", json={**request, "step": 0}), 422, "validation")


@pytest.mark.parametrize(
    ("schema", "path"),
    [
        ("FKRequest", "/v1/fk"),
        ("IKRequest", "/v1/ik"),
        ("BatchRequest", "/v1/ik/batch"),
        ("SweepRequest", "/v1/ik/sweep"),
        ("JointAnglesRequest", "/v1/joint-angles"),
        ("OsimRequest", "/v1/models/osim"),
    ],
)
def test_every_documented_example_works(client, schema, path):
    examples = client.get("/openapi.json").json()["components"]["schemas"][schema]["examples"]
    assert examples
    for example in examples:
        assert client.post(path, json=example).status_code == 200, example


def test_host_and_port_from_the_environment(monkeypatch):
    from swivel.service import Settings

    monkeypatch.setenv("HOST", "0.0.0.0")
    monkeypatch.setenv("PORT", "9001")
    settings = Settings()
    assert (settings.host, settings.port) == ("0.0.0.0", 9001)
    monkeypatch.setenv("SWIVEL_PORT", "9002")
    assert Settings().port == 9002


def test_unreachable_without_phi_and_in_a_sweep(client):
    far = {"position": [3, 0, 0], "quaternion": [1, 0, 0, 0]}
    body = assert_problem(client.post("/v1/ik", json={"model": "human-arm-left", "pose": far}), 422, "unreachable")
    assert body["distance"] > 2
    assert_problem(client.post("/v1/ik/sweep", json={"model": "human-arm-left", "pose": far}), 422, "unreachable")
