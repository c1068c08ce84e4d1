#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Validates a SARIF log against the SARIF 2.1.0 JSON schema.

usage: validate_sarif.py SCHEMA.json LOG.sarif
Exit 0 when valid, 1 with one line per violation when not, 2 on usage or
a missing dependency (the jsonschema module).
"""
import json
import sys


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        import jsonschema
    except ImportError:
        print("validate_sarif.py: the jsonschema module is missing "
              "(Debian: python3-jsonschema)", file=sys.stderr)
        return 2
    with open(argv[1], encoding="utf-8") as f:
        schema = json.load(f)
    with open(argv[2], encoding="utf-8") as f:
        log = json.load(f)
    validator_class = jsonschema.validators.validator_for(schema)
    validator = validator_class(
        schema, format_checker=validator_class.FORMAT_CHECKER)
    errors = sorted(validator.iter_errors(log), key=lambda e: list(e.path))
    for error in errors:
        path = "/".join(str(p) for p in error.absolute_path)
        print(f"{path or '(root)'}: {error.message}")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
