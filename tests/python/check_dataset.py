#!/usr/bin/python3
"""Checks a swerve dataset against schema/dataset.schema.json with h5py alone.

Independent of the C++ reader: it only knows the HDF5 file and the JSON
schema. Prints one JSON object (what it read, and the problems found) and
exits 0 when the file follows the schema, 1 when it does not, 2 on usage errors.

    /usr/bin/python3 tests/python/check_dataset.py data.h5 schema/dataset.schema.json
"""
import json
import sys

import h5py
import numpy as np

# The schema's type names, as numpy sees them.
DATASET_KINDS = {"f64": ("f", 8), "i64": ("i", 8), "u64": ("u", 8), "i32": ("i", 4), "u8": ("u", 1)}


def type_ok(dtype, name):
    if name == "str":
        return dtype.kind == "S"
    kind, size = DATASET_KINDS[name]
    return dtype.kind == kind and dtype.itemsize == size


def attr_ok(value, name):
    if name == "string":
        return isinstance(value, (str, bytes))
    if name == "int64":
        return isinstance(value, np.integer) and value.dtype == np.int64
    if name == "uint64":
        return isinstance(value, np.integer) and value.dtype == np.uint64
    if name == "float64":
        return isinstance(value, np.floating) and value.dtype == np.float64
    return False


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def check(path, schema):
    problems = []
    out = {"file": path}
    with h5py.File(path, "r") as f:
        for a in schema["root_attributes"]:
            if a["name"] not in f.attrs:
                problems.append(f"/: attribute {a['name']} is missing")
            elif not attr_ok(f.attrs[a["name"]], a["type"]):
                problems.append(f"/: attribute {a['name']} is {type(f.attrs[a['name']]).__name__}, expected {a['type']}")
        if problems:
            return out, problems
        if text(f.attrs["schema"]) != schema["schema"] or int(f.attrs["schema_version"]) != schema["schema_version"]:
            problems.append("/: schema or schema_version does not match")
        count = int(f.attrs["case_count"])
        out["case_count"] = count
        steer_points = json.loads(text(f.attrs["settings_json"]))["encoding"]["steer_points"]

        summary = None
        for table in schema["tables"]:
            name = table["path"].lstrip("/")
            if name not in f:
                problems.append(f"{table['path']} is missing")
                continue
            ds = f[name]
            rows = ds[()]  # one call: a numpy structured array
            want = [fl["name"] for fl in table["fields"]]
            if list(rows.dtype.names or ()) != want:
                problems.append(f"{table['path']}: fields {rows.dtype.names}, expected {want}")
                continue
            units = [text(u) for u in ds.attrs["units"]]
            for fl, unit in zip(table["fields"], units):
                if not type_ok(rows.dtype[fl["name"]], fl["type"]):
                    problems.append(f"{table['path']}.{fl['name']}: dtype {rows.dtype[fl['name']]}, expected {fl['type']}")
                if unit != fl["unit"] or text(ds.attrs[fl["name"] + "_unit"]) != fl["unit"]:
                    problems.append(f"{table['path']}.{fl['name']}: unit {unit!r}, expected {fl['unit']!r}")
            if len(rows) != count:
                problems.append(f"{table['path']}: {len(rows)} rows, case_count {count}")
            if name == "summary":
                summary = rows

        if summary is None:
            return out, problems
        cases = f[schema["cases"]["path"].lstrip("/")]
        names = sorted(cases.keys())
        if len(names) != count:
            problems.append(f"/cases: {len(names)} groups, case_count {count}")
        index = [int(i) for i in summary["case_index"]]
        if names != [f"{i:06d}" for i in index]:
            problems.append("/cases: group names do not match /summary's case_index")
        for name in names:
            g = cases[name]
            for a in schema["cases"]["attributes"]:
                holder, _, attr = a["name"].rpartition("/@")
                obj = g[holder] if holder else g
                if attr not in obj.attrs:
                    problems.append(f"/cases/{name}: attribute {a['name']} is missing")
                elif not attr_ok(obj.attrs[attr], a["type"]):
                    problems.append(f"/cases/{name}: attribute {a['name']} has the wrong type")
            lengths = {}
            for d in schema["cases"]["datasets"]:
                if d["name"] not in g:
                    problems.append(f"/cases/{name}/{d['name']} is missing")
                    continue
                ds = g[d["name"]]
                if ds.ndim != 1 or not type_ok(ds.dtype, d["type"]):
                    problems.append(f"/cases/{name}/{d['name']}: {ds.dtype} x {ds.shape}, expected 1-D {d['type']}")
                for a in schema["cases"]["dataset_attributes"]:
                    if a not in ds.attrs:
                        problems.append(f"/cases/{name}/{d['name']}: no {a} attribute")
                if "unit" in ds.attrs and text(ds.attrs["unit"]) != d["unit"]:
                    problems.append(f"/cases/{name}/{d['name']}: unit {text(ds.attrs['unit'])!r}, expected {d['unit']!r}")
                lengths[d["name"]] = ds.shape[0] if ds.ndim == 1 else -1
            if lengths.get("genes") != steer_points + 6:
                problems.append(f"/cases/{name}/genes: {lengths.get('genes')} values, expected {steer_points + 6}")
            for same in schema["cases"]["same_length"]:
                if len({lengths.get(d) for d in same}) != 1:
                    problems.append(f"/cases/{name}: {same[0]} and the others of its set differ in length")
        out["cases_checked"] = len(names)
        out["success"] = int(np.sum(summary["success"]))
        out["surfaces"] = sorted({text(s) for s in summary["surface"]})
    return out, problems


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(sys.argv[2]) as s:
        schema = json.load(s)
    try:
        out, problems = check(sys.argv[1], schema)
    except (OSError, KeyError, ValueError) as e:
        out, problems = {"file": sys.argv[1]}, [f"cannot read: {e}"]
    out["problems"] = problems
    print(json.dumps(out))
    return 0 if not problems else 1


if __name__ == "__main__":
    sys.exit(main())
