"""The repository's files for the checks of the tree (tests/layers_test.py, tests/docs/links_test.py)."""
import os
import subprocess


def tree_files():
    """The files git tracks, from the current directory (the repository's root); in a tree without
    .git (git archive, the clean root), every file but the builds'."""
    listed = subprocess.run(['git', 'ls-files'], capture_output=True, text=True, check=False)
    if listed.returncode == 0:
        return listed.stdout.split()
    files = []
    for folder, subfolders, names in os.walk('.'):
        subfolders[:] = [d for d in subfolders if d not in ('.git', 'build')]
        files += [os.path.relpath(os.path.join(folder, name)) for name in names]
    return files
