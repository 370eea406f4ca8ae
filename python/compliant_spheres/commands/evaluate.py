"""`compliant-spheres evaluate`: the model at one state or for a CSV table."""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

from ..model import (
    CORRELATION_MODELS,
    NETWORK_MODELS,
    ONSET_MODELS,
    PHIC_MODELS,
    PRESET_NAMES,
    RADIAL_MODELS,
    RESTITUTION_MODELS,
    kappa_star,
)
from ..table import evaluate_table, format_value, model_from_key, overflow_message


def register(commands: argparse._SubParsersAction) -> None:
    """`evaluate`: one state from flags, or a table from --input/--output."""
    parser = commands.add_parser(
        "evaluate",
        help="evaluate the model at one state or for a CSV table of states",
        description="Evaluate T, p, s, s/p, L, regime, collision frequency, pPrime and Gamma (MODEL.md).",
    )
    parser.add_argument("--input", type=Path, help="CSV of states (see README for the columns)")
    parser.add_argument("--output", type=Path, help="CSV to write: the input columns plus the outputs")
    parser.add_argument("--phi", type=float, help="solid volume fraction, 0 <= phi < 1")
    parser.add_argument("--shear-rate", type=float, help="shear rate u' (1/s), >= 0")
    parser.add_argument("--div-u", type=float, default=0.0, help="divergence of the velocity (1/s)")
    parser.add_argument("--kn", type=float, help="contact stiffness (N/m), > 0; needed with compliance")
    parser.add_argument("--rho-p", type=float, help="particle density (kg/m3), > 0")
    parser.add_argument("--sigma", type=float, help="sphere diameter (m), > 0")
    parser.add_argument("--e", type=float, help="normal restitution, 0 < e < 1")
    parser.add_argument("--mu", type=float, help="sliding friction, >= 0")
    parser.add_argument("--beta0", type=float, default=0.0, help="tangential restitution, -1..1")
    parser.add_argument("--phic", type=float, help="critical volume fraction (default: from mu)")
    parser.add_argument("--effects", default="all", help="all, none or names joined by +")
    parser.add_argument(
        "--closures",
        "--preset",
        dest="preset",
        default="",
        choices=PRESET_NAMES,
        help="closure preset: default (MODEL.md) or calibrated (fitted to DEM); named closures override it",
    )
    parser.add_argument("--radial", default="", choices=RADIAL_MODELS, help="radial distribution")
    parser.add_argument(
        "--restitution", default="", choices=RESTITUTION_MODELS, help="effective restitution closure"
    )
    parser.add_argument("--correlation", default="", choices=CORRELATION_MODELS, help="correlation length")
    parser.add_argument("--critical", default="", choices=PHIC_MODELS, help="critical volume fraction")
    parser.add_argument(
        "--network", default="", choices=NETWORK_MODELS, help="stress ratio of the contact network above phic"
    )
    parser.add_argument(
        "--onset", default="", choices=ONSET_MODELS, help="onset of the contact network at phic"
    )
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")
    parser.set_defaults(handler=handle)


def _json_value(value: object) -> object:
    """A JSON value: strings as they are, finite numbers as floats, NaN and ±inf as null (JSON has none)."""
    if isinstance(value, str):
        return value
    number = float(value)
    return number if math.isfinite(number) else None


def handle(args: argparse.Namespace) -> int:
    """Handle `evaluate`."""
    if args.input or args.output:
        if not (args.input and args.output):
            raise ValueError("--input and --output go together")
        count = evaluate_table(args.input, args.output)
        print(f"evaluated {count} states into {args.output}", file=sys.stderr)
        return 0
    required = {
        "--phi": args.phi,
        "--shear-rate": args.shear_rate,
        "--rho-p": args.rho_p,
        "--sigma": args.sigma,
        "--e": args.e,
        "--mu": args.mu,
    }
    missing = [flag for flag, value in required.items() if value is None]
    if missing:
        raise ValueError(f"missing {', '.join(missing)} (or give --input/--output)")
    key = (
        args.kn,
        args.rho_p,
        args.sigma,
        args.e,
        args.mu,
        args.beta0,
        args.phic,
        args.effects,
        args.preset,
        args.radial,
        args.restitution,
        args.correlation,
        args.critical,
        args.network,
        args.onset,
    )
    if not args.effects.strip():
        raise ValueError("--effects = '' names no effect; admissible: all, none or names joined by +")
    model = model_from_key(key)
    with np.errstate(all="ignore"):  # an overflow is reported by name below
        out = model.evaluate(args.phi, args.shear_rate, args.div_u)
    values: dict[str, object] = {
        "T": float(out.T),
        "p": float(out.p),
        "s": float(out.s),
        "ratio": float(out.ratio),
        "L": float(out.L),
        "regime": str(out.regime),
        "collision_frequency": float(out.collision_frequency),
        "pPrime": float(out.p_prime),
        "nu": float(out.nu),
        "Gamma": float(out.Gamma),
        "phic": model.phic,
        "epsilon": model.epsilon,
        "J": model.pair_correction,
        "contact_duration": model.contact_duration,
        "T_star": float(out.T_star),
        "p_star": float(out.p_star),
        "s_star": float(out.s_star),
    }
    row = {"shear_rate": repr(args.shear_rate), "div_u": repr(args.div_u)}
    columns = {name: np.atleast_1d(value) for name, value in values.items()}
    message = overflow_message(columns, row, 0)
    if message is not None:
        raise ValueError(message.replace("shear_rate =", "--shear-rate =").replace("div_u =", "--div-u ="))
    if args.kn is not None and args.shear_rate > 0:
        with np.errstate(all="ignore"):
            kappa = float(
                kappa_star(np.float64(args.kn), args.rho_p, args.sigma, np.float64(args.shear_rate))
            )
        values["kappa_star"] = kappa  # inf where u' underflows: a rigid limit, said as such
    if args.json:
        print(json.dumps({k: _json_value(v) for k, v in values.items()}, allow_nan=False))
    else:
        for name, value in values.items():
            print(f"{name:20s} {format_value(value)}")
    return 0
