"""Reading the tidy CSV and JSON files of a run folder. Every error names the file, and where it
can the column and the line (an editor's line numbers: the header is line 1)."""

import csv
import json
import math
import os

import numpy as np

from .errors import RunFolderError


def read_csv_columns(path, required, text_columns):
    """A CSV as {column: array}: numbers as floats (a blank field is NaN: an undefined point, a
    missing value), text_columns as strings."""
    if not os.path.isfile(path):
        raise RunFolderError(f"{path}: file not found")
    try:
        with open(path, newline="", encoding="utf-8-sig") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                raise RunFolderError(f"{path}: file is empty (no header line)")
            header = [h.strip() for h in header]
            missing = [c for c in required if c not in header]
            if missing:
                names = ", ".join(f"'{c}'" for c in missing)
                raise RunFolderError(f"{path}: missing column{'s' if len(missing) > 1 else ''} {names}")
            rows = [r for r in reader if any(field.strip() for field in r)]
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise RunFolderError(f"{path}: cannot read: {e}") from None
    if not rows:
        raise RunFolderError(f"{path}: no data rows")

    columns = {}
    for j, name in enumerate(header):
        if name in columns or not name:
            continue
        cells = [r[j].strip() if j < len(r) else "" for r in rows]
        if name in text_columns:
            columns[name] = np.array(cells, dtype=object)
            continue
        values = np.empty(len(cells))
        for i, cell in enumerate(cells):
            try:
                values[i] = float(cell) if cell else math.nan
            except ValueError:
                raise RunFolderError(
                    f"{path}: column '{name}', line {i + 2}: not a number: {cell!r}") from None
        columns[name] = values
    return columns


def force_magnitude(columns, prefix=""):
    """|F| in N of the columns {prefix}Fx_N, {prefix}Fy_N, {prefix}Fz_N (arrays, or a row)."""
    return np.sqrt(columns[f"{prefix}Fx_N"] ** 2 + columns[f"{prefix}Fy_N"] ** 2 +
                   columns[f"{prefix}Fz_N"] ** 2)


def read_json_object(path):
    """A JSON file whose top level is an object; anything else is a RunFolderError naming it."""
    try:
        with open(path, encoding="utf-8") as f:
            value = json.load(f)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise RunFolderError(f"{path}: not valid JSON: {e}") from None
    if not isinstance(value, dict):
        raise RunFolderError(f"{path}: expected a JSON object at the top level")
    return value


def dig(obj, *keys):
    """obj["a"]["b"]... or None: every key beyond the contract's core is optional."""
    for k in keys:
        if not isinstance(obj, dict) or k not in obj:
            return None
        obj = obj[k]
    return obj


def as_float(value):
    """A finite float, or None."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def vector3(value):
    """A finite 3-vector from JSON, or None."""
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        return None
    v = [as_float(x) for x in value]
    return np.array(v) if all(x is not None for x in v) else None


def check_times(path, t):
    """A time_s column without holes."""
    bad = np.flatnonzero(~np.isfinite(t))
    if bad.size:
        raise RunFolderError(f"{path}: column 'time_s', line {bad[0] + 2}: empty")
