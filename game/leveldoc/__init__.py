"""The level-file reference and templates, written from the schema in code.

``docs/levels.md`` is :func:`generate_docs` (``python -m game docs`` writes it, a test
checks the committed file is current), and ``python -m game new-level`` writes
:func:`template`. Both walk the pydantic models of ``game.core.level``, every game's
settings and every kind's ``Params``, so the docs cannot drift from validation.

* ``game.leveldoc.fields``: how one key reads (type, unit, range, default), values
  written as TOML, example entries, a model's keys as a Markdown table;
* ``game.leveldoc.reference``: docs/levels.md as a whole;
* ``game.leveldoc.template``: the commented level of ``new-level``.

The names are importable from ``game.leveldoc`` as they were when it was one module.
"""

from game.leveldoc.fields import (
    default_of,
    default_text,
    example_entry,
    example_value,
    first_line,
    key_table,
    num,
    range_text,
    toml_block,
    toml_value,
    type_text,
    unit_text,
)
from game.leveldoc.reference import (
    HEADER_NOTE,
    PATH_EXAMPLE,
    generate_docs,
    level_pictures,
    level_titles,
)
from game.leveldoc.template import TEMPLATE_SPACING, shipped_kinds, template

__all__ = ["HEADER_NOTE", "PATH_EXAMPLE", "TEMPLATE_SPACING", "default_of", "default_text",
           "example_entry", "example_value", "first_line", "generate_docs", "key_table",
           "level_pictures", "level_titles", "num", "range_text", "shipped_kinds",
           "template", "toml_block", "toml_value", "type_text", "unit_text"]
