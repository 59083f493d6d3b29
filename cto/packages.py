"""Files inside installed Python packages: a robot named by package and path.

``robot: {urdf: {package: example-robot-data, path: robots/solo_description/robots/solo12.urdf}}``
finds the file among the installed distribution's files (wheels put data under prefixes such
as ``cmeel.prefix/share/<package>/``, so the path is matched as a suffix). The URDF's
``package://`` mesh references resolve from its folder as for any URDF.
"""

from __future__ import annotations

import difflib
import importlib.metadata
import re
from pathlib import Path

from cto.errors import CtoError
from cto.registry import did_you_mean


class PackageFileError(CtoError):
    """A package or a file in it that cannot be found."""


def package_file(package: str, path: str) -> Path:
    """The installed file of distribution ``package`` whose path ends with ``path``."""
    try:
        dist = importlib.metadata.distribution(package)
    except importlib.metadata.PackageNotFoundError:
        raise PackageFileError(_not_installed(package)) from None
    wanted = Path(path).as_posix().strip("/")
    files = [str(f) for f in dist.files or ()]
    found = [f for f in files if f == wanted or f.endswith("/" + wanted)]
    if len(found) > 1:
        raise PackageFileError(f"{wanted!r} matches {len(found)} files of {package} ({', '.join(found[:3])}, ...): give more of its path")
    if not found:
        suffix = Path(wanted).suffix
        candidates = [f for f in files if f.endswith(suffix)] if suffix else files
        by_name = {Path(f).name: f for f in candidates}
        close = did_you_mean(Path(wanted).name, list(by_name))
        hint = f" (did you mean {_like(by_name[close.split(chr(39))[1]], wanted)!r}?)" if close else ""
        raise PackageFileError(f"no file {wanted!r} in package {package}{hint}")
    return Path(str(dist.locate_file(found[0]))).resolve()


def _normal(name: str) -> str:
    """A distribution name as pip compares them (PEP 503): case and runs of ``-_.`` aside."""
    return re.sub(r"[-_.]+", "-", name).lower()


def _not_installed(package: str) -> str:
    """Says ``package`` is not installed, with the closest installed distribution's name when
    one is close. No install hint: a misspelt name may be someone else's package on PyPI, and
    a name that is not on PyPI at all is not ours to advertise."""
    names = [d.metadata["Name"] for d in importlib.metadata.distributions()]
    installed = {_normal(name): name for name in names if name}
    close = difflib.get_close_matches(_normal(package), list(installed), n=1, cutoff=0.8)
    hint = f" (did you mean {installed[close[0]]!r}?)" if close else ""
    return f"package {package!r} is not installed{hint}"


def _like(found: str, wanted: str) -> str:
    """``found`` from where ``wanted`` starts (its first folder), as the user would write it."""
    parts, first = found.split("/"), wanted.split("/")[0]
    return "/".join(parts[parts.index(first):]) if first in parts else found
