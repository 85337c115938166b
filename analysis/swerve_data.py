"""Reading swerve's dataset files (schema/dataset.md) with h5py, no plotting.

Every check a user's file can fail raises DatasetError with one line naming the
file and what is wrong; the command-line front end turns it into exit code 2.
"""
import json
import os
from dataclasses import dataclass, field

import h5py
import numpy as np

SCHEMA_NAME = "swerve-dataset"
SCHEMA_VERSION = 4

# docs/method.md §2's road: not stored in the files because swerve has no option to change it.
LANE_WIDTH_M = 3.5
RIGHT_EDGE_Y_M = -1.75
LEFT_EDGE_Y_M = 5.25
EGO_LANE_CENTRE_Y_M = RIGHT_EDGE_Y_M + 0.5 * LANE_WIDTH_M
LANE_DIVIDER_Y_M = RIGHT_EDGE_Y_M + LANE_WIDTH_M


class DatasetError(Exception):
    """A file that is not what the command needs (the user's mistake, not a bug)."""


def _text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def _json_attr(path, f, name):
    if name not in f.attrs:
        raise DatasetError(f"{path}: root attribute '{name}' is missing")
    try:
        return json.loads(_text(f.attrs[name]))
    except json.JSONDecodeError as e:
        raise DatasetError(f"{path}: root attribute '{name}' is not valid JSON ({e.msg})") from None


def open_dataset(path, schema_name=SCHEMA_NAME, schema_version=SCHEMA_VERSION, writer="swerve solve or generate",
                 groups=("summary", "cases")):
    """Opens a swerve file read-only after checking its schema (a dataset by default) and that it has
    `groups` (groups or datasets); returns the h5py.File."""
    if not os.path.exists(path):
        raise DatasetError(f"{path}: no such file")
    if os.path.isdir(path):
        raise DatasetError(f"{path}: is a directory, expected a swerve dataset (.h5)")
    if not h5py.is_hdf5(path):
        raise DatasetError(f"{path}: not an HDF5 file (expected a {schema_name} file written by {writer})")
    f = h5py.File(path, "r")
    try:
        if "schema" not in f.attrs:
            hint = " (it looks like a 'swerve simulate' output: a trajectory, not solved cases)" \
                if "trajectory" in f else ""
            raise DatasetError(f"{path}: HDF5 file without the root attribute schema='{schema_name}'{hint}")
        schema = _text(f.attrs["schema"])
        if schema != schema_name:
            raise DatasetError(f"{path}: root attribute schema is '{schema}', expected '{schema_name}'")
        version = int(f.attrs.get("schema_version", -1))
        if version != schema_version:
            raise DatasetError(f"{path}: schema_version {version} is not the one these scripts read ({schema_version})")
        for group in groups:
            if group not in f:
                raise DatasetError(f"{path}: /{group} is missing")
        return f
    except BaseException:
        f.close()
        raise


@dataclass
class Dataset:
    """The parts of a dataset file the plots use; summary is a numpy structured array."""
    path: str
    summary: np.ndarray
    settings: dict
    vehicle: dict
    file: h5py.File = field(repr=False)

    @property
    def case_indices(self):
        return [int(i) for i in self.summary["case_index"]]

    def surface_mu(self, surface):
        """The surface's peak friction coefficient (Pacejka D)."""
        tyres = self.vehicle.get("tyres", {})
        if surface not in tyres:
            raise DatasetError(f"{self.path}: vehicle_json has no tyre set '{surface}'")
        return float(tyres[surface]["D"])

    def close(self):
        self.file.close()


def load(path):
    f = open_dataset(path)
    try:
        summary = f["summary"][()]
        for name in ("case_index", "speed_kmh", "surface", "gap_m", "success"):
            if summary.dtype.names is None or name not in summary.dtype.names:
                raise DatasetError(f"{path}: /summary has no field '{name}'")
        return Dataset(path, summary, _json_attr(path, f, "settings_json"), _json_attr(path, f, "vehicle_json"), f)
    except BaseException:
        f.close()
        raise


def summary_text(row, name):
    return _text(row[name])


@dataclass
class Case:
    """One solved case: its attributes, the input, trajectory and history columns."""
    index: int
    attrs: dict
    inputs: dict
    trajectory: dict
    history: dict
    summary: np.void


def _columns(path, group, where, required):
    if where not in group:
        raise DatasetError(f"{path}: {group.name}/{where} is missing")
    g = group[where]
    cols = {name: np.asarray(g[name][()]) for name in g if isinstance(g[name], h5py.Dataset)}
    for name in required:
        if name not in cols:
            raise DatasetError(f"{path}: {g.name}/{name} is missing")
    return cols


TRAJECTORY_COLUMNS = ("t_s", "x_m", "y_m", "psi_rad", "vx_mps", "vy_mps", "steer_rad", "brake_n",
                      "alpha_f_rad", "alpha_r_rad", "fx_f_n", "fx_r_n", "fy_f_n", "fy_r_n", "fz_f_n", "fz_r_n",
                      "ay_mps2", "beta_rad")


def pick_case_index(path, indices, case_index, what, holder):
    """`case_index` if the file lists it, the first when None; a DatasetError naming the --case otherwise."""
    if not indices:
        raise DatasetError(f"{path}: the {holder} holds no {what}s")
    if case_index is None:
        return indices[0]
    if case_index not in indices:
        listed = f"{indices[0]}..{indices[-1]}" if len(indices) > 1 else f"{indices[0]}"
        raise DatasetError(f"{path}: --case {case_index}: no such {what} (the file holds {len(indices)}, "
                           f"indices {listed})")
    return case_index


def load_case(ds, case_index=None):
    """The case with that case_index, or the file's first case when None."""
    indices = ds.case_indices
    case_index = pick_case_index(ds.path, indices, case_index, "case", "dataset")
    row = ds.summary[indices.index(case_index)]
    name = f"{case_index:06d}"
    if name not in ds.file["cases"]:
        raise DatasetError(f"{ds.path}: /cases/{name} is missing although /summary lists case {case_index}")
    g = ds.file["cases"][name]
    attrs = {k: (_text(v) if isinstance(v, (bytes, str)) else v) for k, v in g.attrs.items()}
    for key in ("speed_kmh", "surface", "gap_m", "obstacle_offset_m", "obstacle_length_m", "obstacle_width_m"):
        if key not in attrs:
            raise DatasetError(f"{ds.path}: /cases/{name} has no attribute '{key}'")
    return Case(case_index, attrs,
                _columns(ds.path, g, "inputs", ("t_s", "steer_rad", "brake_n")),
                _columns(ds.path, g, "trajectory", TRAJECTORY_COLUMNS),
                _columns(ds.path, g, "history", ("generation", "best_objective", "best_violation")),
                row)


def body_geometry_m(vehicle, path="vehicle_json"):
    """CG to front bumper, CG to rear bumper and body width, from vehicle_json."""
    v = vehicle.get("vehicle", {})
    try:
        return (float(v["cg_to_front_axle_m"]) + float(v["front_overhang_m"]),
                float(v["cg_to_rear_axle_m"]) + float(v["rear_overhang_m"]),
                float(v["body_width_m"]))
    except KeyError as e:
        raise DatasetError(f"{path}: vehicle_json has no vehicle.{e.args[0]}") from None


# ---- swerve replay files (generator/replay/replay_file.hpp) ----------------------

REPLAY_SCHEMA_NAME = "swerve-replay"
REPLAY_SCHEMA_VERSION = 1
DRIVERS = ("fuzzy", "optimiser", "brake")


@dataclass
class Replay:
    """A `swerve replay` file: the summary (numpy structured array) and the vehicle."""
    path: str
    summary: np.ndarray
    vehicle: dict
    file: h5py.File = field(repr=False)

    @property
    def case_indices(self):
        return [int(i) for i in self.summary["case_index"]]

    def close(self):
        self.file.close()


def load_replay(path):
    f = open_dataset(path, REPLAY_SCHEMA_NAME, REPLAY_SCHEMA_VERSION, "swerve replay")
    try:
        summary = f["summary"][()]
        needed = ["case_index", "speed_kmh", "surface", "gap_m"] + [f"{d}_success" for d in DRIVERS]
        for name in needed:
            if summary.dtype.names is None or name not in summary.dtype.names:
                raise DatasetError(f"{path}: /summary has no field '{name}'")
        return Replay(path, summary, _json_attr(path, f, "vehicle_json"), f)
    except BaseException:
        f.close()
        raise


@dataclass
class ReplayCase:
    """One scenario of a replay file: its attributes and each driver's trajectory."""
    index: int
    attrs: dict
    trajectories: dict  # driver -> columns
    controls: dict      # the fuzzy controller's commands and features
    summary: np.void


def load_replay_case(rp, case_index=None):
    indices = rp.case_indices
    case_index = pick_case_index(rp.path, indices, case_index, "scenario", "replay file")
    name = f"{case_index:06d}"
    if name not in rp.file["cases"]:
        raise DatasetError(f"{rp.path}: /cases/{name} is missing although /summary lists scenario {case_index}")
    g = rp.file["cases"][name]
    attrs = {k: (_text(v) if isinstance(v, (bytes, str)) else v) for k, v in g.attrs.items()}
    trajectories = {}
    for d in DRIVERS:
        if d not in g:
            raise DatasetError(f"{rp.path}: /cases/{name}/{d} is missing")
        trajectories[d] = _columns(rp.path, g[d], "trajectory", ("t_s", "x_m", "y_m", "psi_rad", "steer_rad",
                                                                 "brake_n", "ay_mps2", "obstacle_x_m"))
    controls = _columns(rp.path, g["fuzzy"], "controls", ("t_s", "steer_cmd_rad", "brake_cmd_n"))
    return ReplayCase(case_index, attrs, trajectories, controls, rp.summary[indices.index(case_index)])


@dataclass
class TrainingSet:
    """The samples a rulebase was fitted on (swerve fit's .train.h5), side-normalised."""
    path: str
    feature_names: list
    output_names: list
    features: np.ndarray  # samples x features
    outputs: np.ndarray   # samples x outputs
    heldout: np.ndarray   # 1 where the sample's case was held back


def load_training_set(path):
    # Versions 3 to 6 (sixteen features; 4 measures clear_ratio at the front axle; 5 adds each
    # sample's DAgger iteration, source and weight; 6 its push labels) read as 2 did: the
    # features go by their names.
    with open_dataset(path, "swerve-training-set", 6, "swerve fit", groups=("features", "outputs", "heldout")) as f:
        return TrainingSet(path, [_text(x) for x in f.attrs["feature_names"]],
                           [_text(x) for x in f.attrs["output_names"]], f["features"][()], f["outputs"][()],
                           f["heldout"][()])
