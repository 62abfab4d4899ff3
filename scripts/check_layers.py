#!/usr/bin/env python3
"""Checks every project #include against the layer table below (ctest: include_layers).

Each folder (a layer) names the layers it builds on; it may include its own headers and those of
every layer reachable through the table, nothing else. The table itself must have no loop, so no
include can run upward. A folder under core/ missing from the table is an error too, as is an
include of a path the table does not know: a new folder gets its row before its first include.

Usage: check_layers.py ROOT     (ROOT: the repository; prints each wrong include, exits 1)
"""

import pathlib
import re
import sys

# layer -> the layers it builds on (directly; what those build on is allowed too). "proto" is the
# generated protobuf and gRPC code (zermelo/v1/..., grpc/health/v1/...). An entry ending in ".h"
# allows that one header and nothing else of its folder.
LAYERS = {
    "core/common": [],
    "core/geo": ["core/common"],
    "core/graph": ["core/common"],
    "core/forecast": ["core/common"],
    "core/departure": ["core/common"],
    "core/field": ["core/common", "core/geo", "core/graph", "core/forecast"],
    "core/cost": ["core/field"],
    "core/control": ["core/field"],
    "core/search": ["core/cost", "core/control", "core/graph"],
    "core/plan": ["core/common", "core/geo"],
    "core/route": ["core/search", "core/plan"],
    "core/zones": ["core/common", "core/geo", "core/graph"],
    "core/formats": ["core/field", "core/plan", "core/zones"],
    "core/spread": ["core/route"],
    "core/mission": ["core/route", "core/formats", "core/departure", "core/spread"],
    "core/compare": ["core/mission"],
    "proto": [],
    "rpc": [],
    # The mission's proto <-> core conversions: messages only (no gRPC; "proto" is both).
    "api": ["core/mission", "proto"],
    # zermelo-plan: the client's flags and printing (its gRPC-free zermelo_cli_text) over api/.
    "plan": ["api", "client"],
    "server": ["api", "rpc", "core/compare"],
    # The mission flags both CLIs take (flags -> zermelo.v1 messages): of core, DDMM positions and
    # the mission defaults only.
    "mission_cli": ["proto", "core/formats/webb_ddmm.h", "core/mission/mission_defaults.h"],
    # The CLI speaks to the server only: of core, just the three small libraries it links.
    "client": ["mission_cli", "rpc", "core/common/safe_text.h", "core/common/format.h"],
}
# Folders whose sources are checked (tests/, fuzz/ and the benchmarks may include any layer).
CHECKED_TOP = ["core", "api", "mission_cli", "plan", "server", "client", "rpc"]
# Include prefixes of generated code, and the layer they belong to.
GENERATED = {"zermelo/": "proto", "grpc/": "proto", "google/rpc/": "proto"}

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def layer_of_include(path):
    for prefix, layer in GENERATED.items():
        if path.startswith(prefix):
            return layer
    parts = path.split("/")
    if parts[0] == "core" and len(parts) >= 3:
        return "core/" + parts[1]
    return parts[0] if len(parts) >= 2 else None


def closure(layer, seen=()):
    """Every layer and single header `layer` may include; raises on a loop of the table."""
    if layer in seen:
        raise ValueError("the layer table has a loop: " + " -> ".join(seen + (layer,)))
    allowed = set()
    for below in LAYERS[layer]:
        allowed.add(below)
        if not below.endswith(".h"):
            allowed |= closure(below, seen + (layer,))
    return allowed


def main(argv):
    if len(argv) != 2:
        print("usage: check_layers.py ROOT", file=sys.stderr)
        return 2
    root = pathlib.Path(argv[1])
    errors = []
    for below in [b for deps in LAYERS.values() for b in deps]:
        name = below if not below.endswith(".h") else below.rsplit("/", 1)[0]
        if name not in LAYERS:
            errors.append(f"layer table: '{below}' is not a layer of the table")
    try:
        allowed = {layer: closure(layer) for layer in LAYERS}
    except ValueError as loop:
        print(f"check_layers: {loop}", file=sys.stderr)
        return 1
    for folder in sorted(p for p in (root / "core").iterdir() if p.is_dir()):
        if "core/" + folder.name not in LAYERS:
            errors.append(f"core/{folder.name}/: a folder the layer table has no row for")

    files = 0
    includes = 0
    for top in CHECKED_TOP:
        for source in sorted((root / top).rglob("*")):
            if source.suffix not in (".h", ".cc") or not source.is_file():
                continue
            relative = source.relative_to(root).as_posix()
            own = layer_of_include(relative)
            if own not in LAYERS:
                continue  # a core folder without a row: reported above
            files += 1
            for number, line in enumerate(source.read_text(errors="replace").splitlines(), 1):
                match = INCLUDE.match(line)
                if not match:
                    continue
                includes += 1
                target = match.group(1)
                layer = layer_of_include(target)
                where = f"{relative}:{number}: #include \"{target}\""
                if layer is None:
                    errors.append(f"{where}: name the header from the repository root")
                elif layer not in LAYERS:
                    errors.append(f"{where}: '{layer}' is not a layer of the table")
                elif layer != own and layer not in allowed[own] and target not in allowed[own]:
                    below = ", ".join(sorted(allowed[own])) or "nothing"
                    errors.append(f"{where}: {own} may include only {below}")
    for error in errors:
        print(error, file=sys.stderr)
    if errors:
        print(f"check_layers: {len(errors)} error(s); the table is scripts/check_layers.py",
              file=sys.stderr)
        return 1
    print(f"check_layers: {includes} includes of {files} files follow the {len(LAYERS)} layers")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
