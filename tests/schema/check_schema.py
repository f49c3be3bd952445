"""Checks that the JSON schema is itself valid and that every given file follows it."""
import json
import sys

import jsonschema

schema_path, *files = sys.argv[1:]
with open(schema_path, encoding="utf-8") as f:
    schema = json.load(f)
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
failed = False
for path in files:
    with open(path, encoding="utf-8") as f:
        errors = sorted(validator.iter_errors(json.load(f)), key=lambda e: list(e.path))
    for error in errors:
        failed = True
        print(f"{path}: {'/'.join(map(str, error.path)) or '(top)'}: {error.message}")
print(f"{len(files)} files checked against {schema_path}")
sys.exit(1 if failed else 0)
