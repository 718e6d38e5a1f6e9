r"""Learner markup as text: the formgrader and the feedback page run nothing a learner wrote.

nbgrader's formgrader shows the autograded notebook to the instructor as HTML, in the
instructor's logged-in browser: a learner's ``<img src=x onerror=...>`` in markdown, or a
``display({'text/html': '<script>...'}, raw=True)``, ran there with the instructor's rights (it read
``_xsrf`` from the cookie and PUT full marks to ``/formgrader/api/grade/<id>``).
:class:`SanitizeLearnerOutput` (nbconvert's ``SanitizeHTML``, in autograde and in
``generate_feedback``) escapes every HTML tag that is not plain formatting in markdown and raw
cells and in HTML and markdown outputs, and drops every output type that is neither plain text,
a PNG or JPEG image nor sanitized HTML (JavaScript, SVG, LaTeX, widgets). The check cells'
outputs are the grader's own (:class:`~rotlab.grading.preprocessors.GradeOutsideKernel` writes
them, with the learner's text escaped) and are kept as they are.

>>> import nbformat
>>> nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("<img src=x onerror=alert(1)> **bold**"),
...     nbformat.v4.new_code_cell("", outputs=[nbformat.v4.new_output("display_data", data={
...         "text/html": "<b>ok</b><script>alert(2)</script>", "application/javascript": "alert(3)"})])])
>>> nb, _ = SanitizeLearnerOutput().preprocess(nb, {})
>>> nb.cells[0].source
'&lt;img src="x" onerror="alert(1)"&gt; **bold**'
>>> dict(nb.cells[1].outputs[0].data)
{'text/html': '<b>ok</b>&lt;script&gt;alert(2)&lt;/script&gt;'}

A markdown link or image to a ``javascript:`` (``vbscript:``, ``data:``) address would run on a
click: its address is replaced.

>>> safe_links("[a](javascript:alert(1)) [b](java&#115;cript:x) ![i]( JavaScript:y ) [ok](https://x.org)")
'[a](#unsafe-link) [b](#unsafe-link) ![i]( #unsafe-link ) [ok](https://x.org)'
"""

from __future__ import annotations

import html
import re

from nbconvert.preprocessors.sanitize import SanitizeHTML
from traitlets import Bool, Set

__all__ = ["SanitizeLearnerOutput", "safe_links"]

#: A markdown link's address: inline ``](address`` or a reference definition ``[label]: address``.
_LINK = re.compile(r"(\]\(\s*|^[ ]{0,3}\[[^\]\n]+\]:[ \t]*)(<[^>\n]*>|(?:[^\s()]|\([^\s()]*\))+)", re.M)
_UNSAFE = ("javascript:", "vbscript:", "data:")


def safe_links(markdown: str) -> str:
    """``markdown`` with each link or image address that a browser would run replaced by ``#unsafe-link``."""
    def fix(m):
        address = re.sub(r"[\s\x00-\x1f]", "", html.unescape(m.group(2).strip("<>"))).lower()
        return m.group(1) + ("#unsafe-link" if address.startswith(_UNSAFE) else m.group(2))
    return _LINK.sub(fix, markdown)


class SanitizeLearnerOutput(SanitizeHTML):
    """nbconvert's ``SanitizeHTML`` on everything but the check cells' outputs (see the module docstring)."""

    enabled = Bool(True, help="nbconvert's preprocessors are off by default; this one is on where it is listed").tag(
        config=True)
    safe_output_keys = Set({"metadata", "text/plain", "image/png", "image/jpeg"},
                           help="Output types kept as they are (LaTeX is not: MathJax renders links)").tag(config=True)

    def preprocess_cell(self, cell, resources, cell_index):
        if cell.cell_type == "code" and (cell.get("metadata", {}).get("nbgrader") or {}).get("grade"):
            return cell, resources  # the grader's verdict (GradeOutsideKernel), not the learner's output
        if cell.cell_type == "markdown" and cell.get("attachments"):
            cell.attachments = {name: {k: v for k, v in att.items() if k in ("image/png", "image/jpeg")}
                                for name, att in cell.attachments.items()}
        if cell.cell_type == "markdown":
            cell.source = safe_links(cell.source)
        out = super().preprocess_cell(cell, resources, cell_index)
        return out if out is not None else (cell, resources)
