"""The variables and terms of a FuzzyLite Language (FLL) rulebase, for plotting.

Only what the pictures need: names, ranges, terms and their membership
functions (fuzzylite 6.0's shapes, as fuzzy/engine/term.hpp). The rules are not read:
the control surfaces come from `swerve eval`, so they are the engine's own
numbers. Problems raise swerve_data.DatasetError naming the file and line.
"""
import os
from dataclasses import dataclass, field

import numpy as np

from swerve_data import DatasetError

SHAPE_ARITY = {"Triangle": (3, True), "Trapezoid": (4, True), "Gaussian": (2, True), "Constant": (1, False)}


@dataclass
class Term:
    name: str
    shape: str
    params: list

    def membership(self, x):
        """Degree over an array x (fuzzylite's formulas; its 1e-6 tolerances are below a picture's resolution)."""
        x = np.asarray(x, dtype=float)
        p = self.params
        if self.shape == "Constant":
            return np.full_like(x, p[0])
        height = p[SHAPE_ARITY[self.shape][0]] if len(p) > SHAPE_ARITY[self.shape][0] else 1.0
        with np.errstate(divide="ignore", invalid="ignore"):
            if self.shape == "Gaussian":
                return height * np.exp(-((x - p[0]) ** 2) / (2.0 * p[1] ** 2))
            if self.shape == "Triangle":
                a, b, c = p[:3]
                rise = np.where(np.isinf(a), 1.0, (x - a) / (b - a))
                fall = np.where(np.isinf(c), 1.0, (c - x) / (c - b))
                y = np.where(x < b, rise, np.where(x > b, fall, 1.0))
                return height * np.where((x < a) | (x > c), 0.0, y)
            a, b, c, d = p[:4]
            rise = np.where(np.isinf(a), 1.0, np.minimum(1.0, (x - a) / (b - a)))
            fall = np.where(np.isinf(d), 1.0, (d - x) / (d - c))
            y = np.where(x < b, rise, np.where(x <= c, 1.0, fall))
            return height * np.where((x < a) | (x > d), 0.0, y)


@dataclass
class Variable:
    name: str
    minimum: float = float("nan")
    maximum: float = float("nan")
    terms: list = field(default_factory=list)
    default: float = float("nan")


@dataclass
class Rulebase:
    path: str
    name: str
    inputs: list
    outputs: list


def read_fll(path):
    if not os.path.isfile(path):
        raise DatasetError(f"{path}: no such file" if not os.path.exists(path) else f"{path}: not a file")
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except UnicodeDecodeError:
        raise DatasetError(f"{path}: not an FLL rulebase (binary file; expected text starting 'Engine: <name>')") \
            from None
    name, inputs, outputs, current = None, [], [], None
    for number, raw in enumerate(lines, start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        key, sep, value = line.partition(":")
        key, value = key.strip(), value.strip()
        if name is None:
            if key != "Engine" or not sep:
                raise DatasetError(f"{path}:{number}: not an FLL rulebase (expected 'Engine: <name>' first)")
            name = value
            continue
        if key in ("InputVariable", "OutputVariable"):
            current = Variable(value)
            (inputs if key == "InputVariable" else outputs).append(current)
        elif key == "RuleBlock":
            current = None
        elif current is not None and key == "range":
            try:
                current.minimum, current.maximum = (float(w) for w in value.split())
            except ValueError:
                raise DatasetError(f"{path}:{number}: 'range': expected two numbers") from None
        elif current is not None and key == "default":
            current.default = float(value) if value.lower() != "nan" else float("nan")
        elif current is not None and key == "term":
            words = value.split()
            if len(words) < 2 or words[1] not in SHAPE_ARITY:
                raise DatasetError(f"{path}:{number}: 'term': expected '<name> <Triangle|Trapezoid|Gaussian|"
                                   f"Constant> <parameters>'")
            try:
                params = [float(w) for w in words[2:]]
            except ValueError:
                raise DatasetError(f"{path}:{number}: term '{words[0]}': parameters must be numbers") from None
            n, height = SHAPE_ARITY[words[1]]
            if not (len(params) == n or (height and len(params) == n + 1)):
                raise DatasetError(f"{path}:{number}: term '{words[0]}': {words[1]} takes {n} parameters")
            current.terms.append(Term(words[0], words[1], params))
    if name is None:
        raise DatasetError(f"{path}: not an FLL rulebase (empty; expected 'Engine: <name>')")
    for v in inputs + outputs:
        if not (np.isfinite(v.minimum) and np.isfinite(v.maximum) and v.minimum < v.maximum):
            raise DatasetError(f"{path}: variable '{v.name}' has no finite range")
    if len(inputs) < 1 or len(outputs) < 1:
        raise DatasetError(f"{path}: a rulebase needs at least one input and one output variable")
    return Rulebase(path, name, inputs, outputs)
