"""A sweep's nominal row: the row the CSV marks (a `nominal` column), else
the row where every numeric axis has the scenario's own value (its [set]
value where the scenario has none); d_propellant against that one row."""
import configparser
import os

from .table import num


def read_sweep(path):
    """The sweep file's scenario path and its [set] values."""
    section, scenario, sets = None, None, {}
    for line in open(path):
        s = line.split("#")[0].split(";")[0].strip()
        if s.startswith("["):
            section = s.strip("[]").strip()
        elif "=" in s:
            k, v = (x.strip() for x in s.split("=", 1))
            if section == "set":
                sets[k] = v
            if section == "sweep" and k == "scenario":
                scenario = os.path.normpath(os.path.join(os.path.dirname(path), v))
    return scenario, sets


def scenario_value(scenario, sets, key):
    if "." not in key:
        return None
    cp = configparser.ConfigParser(inline_comment_prefixes=("#", ";"))
    if scenario:
        cp.read(scenario)
    sec, k = key.split(".", 1)
    v = num(cp.get(sec, k, fallback=None)) if cp.has_section(sec) else None
    return v if v is not None else num(sets.get(key))


def marked(r):
    return str(r.get("nominal", "")).strip().lower() in ("1", "true", "yes", "nominal")


def close(a, b):
    return a is not None and b is not None and abs(a - b) <= 1e-9 * max(1.0, abs(b))


def find(rows, axes, sweep_path):
    """{(method, tolerance): nominal row} and the nominal axis values."""
    if any("nominal" in r for r in rows[:1]):
        noms = {(r["method"], r["tolerance"]): r for r in rows if marked(r)}
        return noms, {a: num(next(iter(noms.values()))[a]) for a in axes} if noms else {}
    scenario, sets = read_sweep(sweep_path) if os.path.exists(sweep_path) else (None, {})
    values = {a: scenario_value(scenario, sets, a) for a in axes}
    numeric = [a for a in axes if any(num(r[a]) is not None for r in rows)]
    noms = {}
    for r in rows:
        if numeric and all(close(num(r[a]), values[a]) for a in numeric):
            noms.setdefault((r["method"], r["tolerance"]), r)
    return noms, values


def d_propellant(r, noms):
    if num(r.get("d_propellant_kg")) is not None:
        return num(r["d_propellant_kg"])
    n = noms.get((r["method"], r["tolerance"]))
    a, b = num(r.get("total_propellant_kg")), num(n.get("total_propellant_kg")) if n else None
    return a - b if a is not None and b is not None and n is not None else None
