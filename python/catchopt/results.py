"""load_results: a sweep's result database (docs/database.md) as a table."""

import json
import os
import sqlite3

import numpy as np

# Columns stored as REAL or INTEGER that hold whole numbers or booleans.
_INTEGER_COLUMNS = {"cell_index", "N", "iterations"}
_BOOLEAN_COLUMNS = {"oracle_feasible"}


def _database_file(path):
    path = os.fspath(path)
    if os.path.isdir(path):
        path = os.path.join(path, "results.sqlite")
    if not os.path.isfile(path):
        raise ValueError(f"{path}: no result database (expected a sweep's results.sqlite or its folder)")
    return path


def _typed(name, values):
    if name in ("parameters", "result"):
        return np.array([json.loads(v) if v is not None else None for v in values], dtype=object)
    present = [v for v in values if v is not None]
    if name in _BOOLEAN_COLUMNS:
        if len(present) == len(values):
            return np.array([bool(v) for v in values], dtype=bool)
        return np.array([None if v is None else bool(v) for v in values], dtype=object)
    if present and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in present):
        if name in _INTEGER_COLUMNS and len(present) == len(values) and all(float(v).is_integer() for v in present):
            return np.array(values, dtype=np.int64)
        return np.array([np.nan if v is None else float(v) for v in values], dtype=np.float64)
    return np.array(values, dtype=object)


def load_results(dir_or_sqlite, as_dict=False):
    """One row per cell of a sweep, ordered by cell index.

    dir_or_sqlite: a results.sqlite file or the folder holding it. Returns a
    pandas DataFrame when pandas is installed (and as_dict is false), else a
    dict of numpy arrays keyed by column. Numbers are float64 (NaN for NULL;
    N, iterations and cell_index int64), oracle_feasible is bool (pandas'
    nullable "boolean" where some are NULL), parameters and result are the
    parsed JSON objects, and each swept parameter that is not a column
    already gets one."""
    path = _database_file(dir_or_sqlite)
    connection = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        cursor = connection.execute("SELECT * FROM cells ORDER BY cell_index")
        names = [d[0] for d in cursor.description]
        rows = cursor.fetchall()
    finally:
        connection.close()
    columns = {name: _typed(name, [row[k] for row in rows]) for k, name in enumerate(names)}
    if "parameters" in columns:
        swept = []
        for parameters in columns["parameters"]:
            for key in parameters or {}:
                if key not in swept:
                    swept.append(key)
        for key in swept:
            if key not in columns:
                columns[key] = _typed(key, [(p or {}).get(key) for p in columns["parameters"]])
    if as_dict:
        return columns
    try:
        import pandas
    except ImportError:
        return columns
    frame = pandas.DataFrame(columns)
    for name in _BOOLEAN_COLUMNS & set(frame.columns):
        if frame[name].dtype == object:
            frame[name] = frame[name].astype("boolean")
    return frame
