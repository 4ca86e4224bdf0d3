#!/usr/bin/env python3
"""layers_test.py SOURCE_DIR: no folder uses another that docs/architecture.md's table does not allow.

A use is a path a CMake file names (a source, an include directory, a subdirectory: a path from
${PROJECT_SOURCE_DIR}, ${CMAKE_SOURCE_DIR}, the project's root variables or ../) or a C++ #include
with a path from the repository's top (or ../). Each is sorted into the layer of the folder it lies
in; the naming file's layer must be allowed to use it. Comments are left out.
"""
import os
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), 'support'))
from tree_files import tree_files  # noqa: E402 (tests/support/tree_files.py)

# The layer of a repository path: the first prefix it starts with.
LAYERS = [
    ('include/', 'core'), ('src/', 'core'),
    ('firmware/drivers/', 'drivers'), ('firmware/boards/', 'boards'),
    ('firmware/fxr-m3/', 'board programs'), ('firmware/fxr-oled/', 'board programs'),
    ('host/platform/', 'platform'), ('host/', 'programs'), ('firmware/', 'programs'),
    ('bench/', 'bench'), ('examples/', 'examples'), ('tests/data/', 'data'), ('tests/', 'tests'),
    ('cmake/', 'cmake'),
]
# What each layer may use (docs/architecture.md, "Layers"); every layer may read the models and
# textures of tests/data (the built-in body, the bench's bodies) and use the build's functions
# (cmake/), which use nothing else.
ALLOWED = {
    'core': {'core'},
    'drivers': {'core', 'drivers'},
    'boards': {'core', 'drivers', 'boards'},
    'board programs': {'core', 'drivers', 'boards', 'board programs'},  # the float twin: a target
    'platform': {'core', 'platform'},
    'programs': {'core', 'drivers', 'platform', 'programs'},
    'bench': {'core', 'platform', 'programs', 'bench'},
    'examples': {'core', 'drivers', 'examples'},
    'tests': {'core', 'drivers', 'boards', 'board programs', 'platform', 'programs', 'bench', 'examples', 'tests'},
    'cmake': set(),
}
for _uses in ALLOWED.values():
    _uses.update({'data', 'cmake'})
ROOT_VARIABLES = r'\$\{(?:PROJECT_SOURCE_DIR|CMAKE_SOURCE_DIR|_fxr_root|FXR_SOURCE|_fxr_source_dir)\}/'


def layer_of(path):
    for prefix, layer in LAYERS:
        if path.startswith(prefix):
            return layer
    return None


def named_paths(path, text):
    """The repository paths a file names, as (line, path)."""
    folder = os.path.dirname(path)
    is_cmake = path.endswith(('CMakeLists.txt', '.cmake'))
    for number, line in enumerate(text.split('\n'), 1):
        if is_cmake:
            code = line.split('#', 1)[0]
            for m in re.finditer(ROOT_VARIABLES + r'([A-Za-z0-9_./-]+)', code):
                yield number, os.path.normpath(m.group(1))
            for m in re.finditer(r'(?:\$\{CMAKE_CURRENT_(?:SOURCE|LIST)_DIR\}/|(?<![\w}/.])(?=\.\./))((?:\.\./)+[A-Za-z0-9_./-]+)', code):
                yield number, os.path.normpath(os.path.join(folder, m.group(1)))
        else:
            m = re.match(r'\s*#\s*include\s*"([^"]+)"', line)
            if m and (m.group(1).startswith('../') or layer_of(m.group(1))):
                target = m.group(1)
                yield number, os.path.normpath(os.path.join(folder, target) if target.startswith('../') else target)


def main():
    os.chdir(sys.argv[1])
    broken = checked = 0
    for path in tree_files():
        source = layer_of(path)
        if source in (None, 'data'):
            continue
        if not path.endswith(('CMakeLists.txt', '.cmake', '.cpp', '.hpp', '.h', '.c')):
            continue
        with open(path, encoding='utf-8', errors='replace') as f:
            text = f.read()
        for number, target_path in named_paths(path, text):
            target = layer_of(target_path + '/') or layer_of(target_path)
            if target is None:
                continue
            checked += 1
            if target in ALLOWED[source]:
                continue
            print(f'FAIL: {path}:{number}: {source} uses {target_path} ({target}), '
                  f'which docs/architecture.md does not allow it')
            broken += 1
    print(f'{checked} uses across folders, {broken} not allowed (docs/architecture.md)')
    return 1 if broken else 0


if __name__ == '__main__':
    sys.exit(main())
