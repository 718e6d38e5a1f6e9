"""Refresh ``values.schema.json`` here from the Zero to JupyterHub chart's ``jupyterhub/values.schema.yaml``.

    python hub/z2jh/update_schema.py path/to/values.schema.yaml --chart-version 4.4.0 --commit SHA

The chart's schema is not on a package registry (the chart is published on its own Helm repository),
so tests/test_hub_z2jh.py validates ``config.yaml`` against this copy. It is the schema the chart itself
ships as ``values.schema.json`` (its ``tools/generate-json-schema.py`` drops the ``description`` texts,
as this does); the chart is BSD-3-Clause licensed, Copyright (c) 2017, Project Jupyter Contributors.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent


def trimmed(schema):
    """The schema without its documentation: every ``description`` that is a JSON-schema keyword."""
    if isinstance(schema, dict):
        out = {}
        for key, value in schema.items():
            if key == "description" and isinstance(value, str):
                continue
            if key in ("properties", "patternProperties", "definitions", "$defs"):
                out[key] = {name: trimmed(sub) for name, sub in value.items()}
            else:
                out[key] = trimmed(value)
        return out
    if isinstance(schema, list):
        return [trimmed(v) for v in schema]
    return schema


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("schema", type=Path)
    parser.add_argument("--chart-version", required=True)
    parser.add_argument("--commit", required=True)
    args = parser.parse_args(argv)
    schema = trimmed(yaml.safe_load(args.schema.read_text()))
    schema = {"$comment": (f"Zero to JupyterHub's Helm chart 'jupyterhub' {args.chart_version} (github.com/jupyterhub/"
                           f"zero-to-jupyterhub-k8s, commit {args.commit}, jupyterhub/values.schema.yaml) without its "
                           "description texts, as the chart ships it in values.schema.json. BSD-3-Clause, Copyright "
                           "(c) 2017, Project Jupyter Contributors. Refresh with hub/z2jh/update_schema.py."),
              "x-chart-version": args.chart_version, **schema}
    (HERE / "values.schema.json").write_text(json.dumps(schema, indent=1, sort_keys=False) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
