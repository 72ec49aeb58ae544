"""proxemics: learning proxemics for personalized human-robot social interaction.

The C++ library's social field, fuzzy engine, personal memory and T-RRT planner on numpy arrays
(docs/python.md):

    import numpy as np
    from proxemics import social, planning
    people = [social.Person((2.0, 2.2), facing=np.pi, gender="female", relationship=0.4)]
    field = social.SocialField(people, robot=(0.5, 0.5))
    plan = planning.Trrt(field, bounds=((0, 0), (5, 5))).solve((0.5, 0.5), (4.5, 4.5))

Submodules: social, fuzzy, personal, planning. Every error the library raises derives from
proxemics.Error: InputError (also a ValueError), FileError (an OSError), NotFoundError (a
LookupError) and StateError (a RuntimeError); a wrong dtype raises TypeError.
"""

import sys as _sys

from ._core import (Error, FileError, InputError, NotFoundError, StateError, __version__, fuzzy,
                    personal, planning, social)

for _name in ("social", "fuzzy", "personal", "planning"):
    _sys.modules[__name__ + "." + _name] = globals()[_name]
del _name

__all__ = ["Error", "InputError", "FileError", "NotFoundError", "StateError", "social", "fuzzy",
           "personal", "planning", "__version__"]
