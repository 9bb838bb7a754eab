"""Golden vectors for manikin-smplx from the reference package `smplx` (PyPI 0.1.28, PyTorch).

Writes, under crates/smplx/tests/fixtures/:
  SMPLX_NEUTRAL_tiny.npz   a random model in the official SMPL-X layout (synthetic, V=96, 400 shape dirs,
                           486 pose dirs, all keys the package reads), small enough to commit
  vectors_tiny_<case>.npz  inputs `in_*` (float32, batch 4) and the package's outputs `out_*` (float64 model)
                           for six configurations, plus `vertex_ids` (the 21 extra-joint vertices, remapped
                           for this mesh as the package hard-codes ids up to 9929)
  SMPL_NEUTRAL_tiny.npz, SMPLH_NEUTRAL_tiny.npz and vectors_tiny_smpl.npz, vectors_tiny_smplh_pca6.npz: the
                           same for the SMPL (24 joints) and SMPL+H (52 joints) layouts

Usage: python3 scripts/reference/smplx_vectors.py   (needs numpy, torch, smplx)
"""
import pathlib
import pickle
import tempfile

import numpy as np
import smplx
import torch

OUT = pathlib.Path(__file__).resolve().parents[2] / "crates/smplx/tests/fixtures"
PARENTS = [-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 15, 15, 15, 20, 25, 26,
           20, 28, 29, 20, 31, 32, 20, 34, 35, 20, 37, 38, 21, 40, 41, 21, 43, 44, 21, 46, 47, 21, 49, 50, 21,
           52, 53]
V, F, J = 96, 120, 55


def random_model(rng):
    joints = np.zeros((J, 3))
    for j in range(1, J):
        joints[j] = joints[PARENTS[j]] + rng.normal(0, 0.12, 3)
    owner = rng.integers(0, J, V)
    v_template = joints[owner] + rng.normal(0, 0.05, (V, 3))
    weights = np.zeros((V, J))
    for v in range(V):
        js = rng.choice(J, 4, replace=False)
        js[0] = owner[v]
        weights[v, js] = rng.dirichlet(np.ones(4))
    jreg = np.zeros((J, V))
    for j in range(J):
        vs = rng.choice(V, 6, replace=False)
        jreg[j, vs] = rng.dirichlet(np.ones(6))
    f = rng.integers(0, V, (F, 3))
    comps = [np.linalg.qr(rng.normal(size=(45, 45)))[0].T for _ in range(2)]
    return {
        "v_template": v_template.astype(np.float32),
        "f": f.astype(np.uint32),
        "shapedirs": rng.normal(0, 0.01, (V, 3, 400)).astype(np.float32),
        "posedirs": rng.normal(0, 0.01, (V, 3, 486)).astype(np.float32),
        "J_regressor": jreg.astype(np.float32),
        "weights": weights.astype(np.float32),
        # The root's entry is garbage in the wild (4294967295 here).
        "kintree_table": np.array([[4294967295] + PARENTS[1:], list(range(J))], dtype=np.int64),
        "hands_componentsl": comps[0].astype(np.float32),
        "hands_componentsr": comps[1].astype(np.float32),
        "hands_meanl": rng.normal(0, 0.2, 45).astype(np.float32),
        "hands_meanr": rng.normal(0, 0.2, 45).astype(np.float32),
        "lmk_faces_idx": rng.integers(0, F, 51).astype(np.int64),
        "lmk_bary_coords": rng.dirichlet(np.ones(3), 51).astype(np.float32),
        "dynamic_lmk_faces_idx": rng.integers(0, F, (79, 17)).astype(np.int64),
        "dynamic_lmk_bary_coords": rng.dirichlet(np.ones(3), (79, 17)).astype(np.float32),
    }


SMPL_PARENTS = [-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21]
SMPLH_PARENTS = PARENTS[:22] + [p if p < 22 else p - 3 for p in PARENTS[25:]]


def random_body(rng, parents, dirs, hands):
    """A random SMPL or SMPL+H model (no face keys)."""
    j = len(parents)
    m = random_model(rng)
    out = {
        "v_template": m["v_template"],
        "f": m["f"],
        "shapedirs": rng.normal(0, 0.01, (V, 3, dirs)).astype(np.float32),
        "posedirs": rng.normal(0, 0.01, (V, 3, 9 * (j - 1))).astype(np.float32),
        "J_regressor": m["J_regressor"][:j],
        "weights": (m["weights"][:, :j] + 1e-3) / (m["weights"][:, :j] + 1e-3).sum(1, keepdims=True),
        "kintree_table": np.array([[-1] + parents[1:], list(range(j))], dtype=np.int64),
    }
    if hands:
        for k in ["hands_componentsl", "hands_componentsr", "hands_meanl", "hands_meanr"]:
            out[k] = m[k]
    return out


def inputs(rng, nb, ne, nh, batch=4, scale=0.4):
    # Global orientations with large yaw so the contour cases visit many look-up rows.
    g = rng.normal(0, scale, (batch, 3))
    g[:, 1] = rng.uniform(-1.2, 1.2, batch)
    return {
        "betas": rng.normal(0, 1, (batch, nb)),
        "expression": rng.normal(0, 1, (batch, ne)),
        "global_orient": g,
        "body_pose": rng.normal(0, scale, (batch, 63)),
        "jaw_pose": rng.normal(0, scale, (batch, 3)),
        "leye_pose": rng.normal(0, scale, (batch, 3)),
        "reye_pose": rng.normal(0, scale, (batch, 3)),
        "left_hand_pose": rng.normal(0, scale, (batch, nh)),
        "right_hand_pose": rng.normal(0, scale, (batch, nh)),
        "transl": rng.normal(0, 0.5, (batch, 3)),
    }


CASES = {
    "aa_nopca": dict(use_pca=False),
    "aa_flathand": dict(use_pca=False, flat_hand_mean=True),
    "pca6": dict(use_pca=True, num_pca_comps=6),
    "pca12_flathand": dict(use_pca=True, num_pca_comps=12, flat_hand_mean=True),
    "contour": dict(use_pca=False, use_face_contour=True),
    "betas16_expr20": dict(use_pca=False, num_betas=16, num_expression_coeffs=20),
}


def main():
    rng = np.random.default_rng(20261212)
    OUT.mkdir(parents=True, exist_ok=True)
    model = random_model(rng)
    np.savez(OUT / "SMPLX_NEUTRAL_tiny.npz", **model)
    # In the order the package appends them to the output joints (VertexJointSelector: face, feet, fingertips).
    names = ["nose", "reye", "leye", "rear", "lear", "LBigToe", "LSmallToe", "LHeel", "RBigToe", "RSmallToe",
             "RHeel", "lthumb", "lindex", "lmiddle", "lring", "lpinky", "rthumb", "rindex", "rmiddle", "rring",
             "rpinky"]
    ids = rng.choice(V, 21, replace=False)
    smplx.body_models.VERTEX_IDS["smplx"] = {n: int(i) for n, i in zip(names, ids)}
    for case, cfg in CASES.items():
        nb = cfg.get("num_betas", 10)
        ne = cfg.get("num_expression_coeffs", 10)
        nh = cfg.get("num_pca_comps", 6) if cfg["use_pca"] else 45
        x = inputs(rng, nb, ne, nh)
        x32 = {k: v.astype(np.float32) for k, v in x.items()}
        with tempfile.TemporaryDirectory() as tmp:
            path = pathlib.Path(tmp) / "SMPLX_NEUTRAL.npz"
            np.savez(path, **model)
            body = smplx.create(str(path), model_type="smplx", batch_size=4, dtype=torch.float64, **cfg)
            with torch.no_grad():
                out = body(**{k: torch.from_numpy(v.astype(np.float64)) for k, v in x32.items()},
                           return_full_pose=True)
        np.savez(
            OUT / f"vectors_tiny_{case}.npz",
            **{f"in_{k}": v for k, v in x32.items()},
            out_vertices=out.vertices.numpy(),
            out_joints=out.joints.numpy(),
            out_full_pose=out.full_pose.numpy(),
            out_v_shaped=out.v_shaped.numpy(),
            vertex_ids=ids.astype(np.int64),
            cfg_use_pca=np.bool_(cfg["use_pca"]),
            cfg_num_pca_comps=np.int64(cfg.get("num_pca_comps", 6)),
            cfg_flat_hand_mean=np.bool_(cfg.get("flat_hand_mean", False)),
            cfg_use_face_contour=np.bool_(cfg.get("use_face_contour", False)),
            cfg_num_betas=np.int64(nb),
            cfg_num_expression=np.int64(ne),
        )
        print(f"{case}: joints {tuple(out.joints.shape)}")
    other_layouts(rng, names)


def other_layouts(rng, names):
    """SMPL (24 joints, 10 shape dirs) and SMPL+H (52 joints, 16 shape dirs, PCA-6 hands)."""
    for prefix, case, parents, dirs, hands in [("SMPL", "smpl", SMPL_PARENTS, 10, False),
                                                ("SMPLH", "smplh_pca6", SMPLH_PARENTS, 16, True)]:
        model = random_body(rng, parents, dirs, hands)
        np.savez(OUT / f"{prefix}_NEUTRAL_tiny.npz", **model)
        ids = rng.choice(V, 21, replace=False)
        smplx.body_models.VERTEX_IDS["smplh"] = {n: int(i) for n, i in zip(names, ids)}
        x = inputs(rng, 10, 0, 6, scale=0.4)
        x = {k: v for k, v in x.items() if k in ("betas", "global_orient", "transl")}
        nbody = 69 if prefix == "SMPL" else 63
        x["body_pose"] = rng.normal(0, 0.4, (4, nbody))
        if hands:
            x["left_hand_pose"] = rng.normal(0, 0.4, (4, 6))
            x["right_hand_pose"] = rng.normal(0, 0.4, (4, 6))
        x32 = {k: v.astype(np.float32) for k, v in x.items()}
        with tempfile.TemporaryDirectory() as tmp:
            # The package reads SMPL only from .pkl (a pickled dict of arrays); SMPL+H from either.
            path = pathlib.Path(tmp) / f"{prefix}_NEUTRAL.pkl"
            with open(path, "wb") as f:
                pickle.dump(model, f)
            cfg = dict(use_pca=True, num_pca_comps=6) if hands else {}
            body = smplx.create(str(path), model_type=prefix.lower(), ext="pkl", batch_size=4, dtype=torch.float64, **cfg)
            with torch.no_grad():
                out = body(**{k: torch.from_numpy(v.astype(np.float64)) for k, v in x32.items()},
                           return_full_pose=True)
        np.savez(
            OUT / f"vectors_tiny_{case}.npz",
            **{f"in_{k}": v for k, v in x32.items()},
            out_vertices=out.vertices.numpy(),
            out_joints=out.joints.numpy(),
            out_full_pose=out.full_pose.numpy(),
            vertex_ids=ids.astype(np.int64),
            cfg_use_pca=np.bool_(hands),
            cfg_num_pca_comps=np.int64(6),
            cfg_num_betas=np.int64(10),
            cfg_num_expression=np.int64(0),
        )
        print(f"{case}: joints {tuple(out.joints.shape)}")


if __name__ == "__main__":
    main()
