"""The learner's own copy of the course: made on first use, brought up to date without losing work.

``make lab`` serves this copy (a git-ignored folder, ``my-course/``), never the course's
tracked notebooks: JupyterLab autosaves what it serves, and a ``git pull`` of a course
update would otherwise conflict with the learner's answers. Each ``make lab`` runs
:func:`update` first, which compares every course notebook with the copy made from its
previous version (recorded in ``my-course/.rotlab-copy.json``, by the hash of each cell's
*source*: running a notebook saves outputs, which do not count as an edit):

* a course notebook that is not in the copy yet is copied (``added``);
* a course notebook that did not change since it was copied is left alone, whatever the
  learner did to their copy;
* a changed course notebook whose copy the learner never edited is replaced by the new
  version (``updated``);
* a changed exercise notebook whose copy the learner edited only in its answer cells
  (nbgrader ``solution`` cells, found by cell id) gets the new version with the learner's
  answer cells carried into it (``merged``);
* an empty cell the learner added (JupyterLab adds one on Shift+Enter in the last cell) is no
  edit, anywhere in the notebook; it is dropped with the old version;
* anything else the learner edited (a lecture notebook, a locked cell, an added cell with text
  in it, an answer cell that the new version no longer has) cannot be carried over safely: the
  learner's file is kept beside the new one as ``<name>.yours-<date>.ipynb`` (``kept``),
  with their answers carried into the new one where their cells still exist.

Nothing in the copy is ever deleted, and the course's own files are only read.

A widget output names a model that exists only while the kernel that made it runs: saved as
it is (JupyterLab autosaves the learner's copy with its widget views), it reopens as "Error
displaying widget: model not found". :func:`pre_save_hook`, which ``make lab`` sets as its
server's ``ContentsManager.pre_save_hook``, saves each widget output as its text fallback
instead (the explorer's "run this cell to see it" line), as the committed notebooks are
saved (``tools/execute_notebooks.py`` uses :func:`strip_widget_views` too), and
:func:`update` does the same to notebooks of the copy saved before that.
Standard library only (notebooks are JSON). From a clone of the course::

    python -m rotlab.learner_copy --course . --into my-course

prints one line per file added, updated, merged or kept.
"""

from __future__ import annotations

import argparse
import copy as _copy
import datetime as _dt
import hashlib
import json
import os
import shutil
import sys
from dataclasses import dataclass
from pathlib import Path

__all__ = ["COURSE_FOLDERS", "RECORD", "WIDGET_VIEW", "WIDGET_MARK", "Change", "update", "strip_widget_views",
           "pre_save_hook", "main"]

#: The course folders the learner's copy holds (the lecture notebooks link to ../exercises/ and back).
COURSE_FOLDERS = ("notebooks", "exercises")
#: The file in the copy that records, per notebook, the cell sources of the version copied.
RECORD = ".rotlab-copy.json"
#: The mime type of a widget view in a saved output.
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
#: Output metadata marking an output saved as the text fallback of a widget view.
WIDGET_MARK = "rotlab_widget"


@dataclass(frozen=True)
class Change:
    """One file :func:`update` wrote: ``path`` (relative to the copy), ``what`` it did, ``kept`` beside it."""

    path: str
    what: str  # "added", "updated", "merged", "kept", "cleaned"
    kept: str | None = None  # the learner's old file, saved beside (relative to the copy)
    carried: tuple[str, ...] = ()  # the answer cells carried into the new version

    def line(self, folder: str = "") -> str:
        """What happened, in one line; paths prefixed with ``folder`` (the copy's name)."""
        path, kept = (folder.rstrip("/") + "/" if folder else "") + self.path, None
        if self.kept:
            kept = (folder.rstrip("/") + "/" if folder else "") + self.kept
        carried = ", ".join(self.carried)
        if self.what == "added":
            return f"added   {path} (new in the course)"
        if self.what == "updated":
            return f"updated {path} (the course's new version; you had not edited it)"
        if self.what == "cleaned":
            return (f"cleaned {path}: its saved widgets are now their 'run this cell to see it' line "
                    "(they showed 'model not found' when reopened); nothing else changed")
        if self.what == "merged":
            return f"merged  {path}: the course's new version, with your answers carried in ({carried})"
        with_answers = f", with your answers carried in ({carried})" if carried else ""
        return f"kept    {path}: the course's new version{with_answers}; your edited file is kept as {kept}"


def _source(cell: dict) -> str:
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else str(src)


def _digest(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


def _cells(nb: dict) -> list[list[str]]:
    """Each cell as [id, type, hash of its source]: what an edit changes and running does not."""
    return [[str(c.get("id", i)), c.get("cell_type", ""), _digest(_source(c))]
            for i, c in enumerate(nb.get("cells", []))]


def _without_empty_added(nb: dict, known: list[list[str]]) -> dict:
    """``nb`` without the empty cells the learner added (ids not in ``known``, a :func:`_cells` list).

    JupyterLab adds an empty cell on Shift+Enter in the last cell (and on "insert cell"): it holds
    no work, so it is not an edit. A course cell the learner emptied is still one (its id is known).
    """
    ids = {cid for cid, _, _ in known}
    cells = [c for i, c in enumerate(nb.get("cells", []))
             if str(c.get("id", i)) in ids or _source(c).strip()]
    return {**nb, "cells": cells} if len(cells) != len(nb.get("cells", [])) else nb


def _is_answer(cell: dict) -> bool:
    meta = (cell.get("metadata") or {}).get("nbgrader") or {}
    return bool(meta.get("solution")) and not meta.get("locked") and not meta.get("grade")


def _read(path: Path) -> dict | None:
    try:
        nb = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, ValueError):
        return None
    return nb if isinstance(nb, dict) and isinstance(nb.get("cells"), list) else None


def _write(path: Path, nb: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".rotlab-tmp")
    tmp.write_text(json.dumps(nb, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    os.replace(tmp, path)


def _copy_file(src: Path, dest: Path) -> None:
    dest.parent.mkdir(parents=True, exist_ok=True)
    tmp = dest.with_name(dest.name + ".rotlab-tmp")
    shutil.copyfile(src, tmp)
    os.replace(tmp, dest)


def _beside(path: Path, when: str) -> Path:
    stem = path.name[: -len(".ipynb")] if path.name.endswith(".ipynb") else path.name
    candidate, n = path.with_name(f"{stem}.yours-{when}.ipynb"), 2
    while candidate.exists():
        candidate, n = path.with_name(f"{stem}.yours-{when}-{n}.ipynb"), n + 1
    return candidate


def _merge(new: dict, mine: dict, base_cells: list[list[str]]) -> tuple[dict, tuple[str, ...], bool]:
    """The new version with the learner's edited answer cells; and whether that carried everything.

    An edit counts where the learner's cell source differs from the version they were given
    (``base_cells``). Everything carries over when every edited or added cell is an answer cell of
    the new version and no cell of the base was deleted.
    """
    base = {cid: (kind, digest) for cid, kind, digest in base_cells}
    new_answers = {str(c.get("id")): c for c in new["cells"] if _is_answer(c) and c.get("id") is not None}
    merged = _copy.deepcopy(new)
    by_id = {str(c.get("id")): c for c in merged["cells"] if c.get("id") is not None}
    carried, complete = [], True
    seen = set()
    for i, cell in enumerate(mine["cells"]):
        cid = str(cell.get("id", i))
        seen.add(cid)
        if base.get(cid) == (cell.get("cell_type", ""), _digest(_source(cell))):
            continue  # as given
        if cid in new_answers and cell.get("cell_type") == new_answers[cid].get("cell_type"):
            target = by_id[cid]
            target["source"] = cell.get("source", "")
            if target.get("cell_type") == "code":
                target["outputs"], target["execution_count"] = [], None
            carried.append(cid)
        else:
            complete = False  # an edited locked cell, an added cell, or an answer the new version lacks
    if set(base) - seen:
        complete = False  # the learner deleted a cell
    return merged, tuple(carried), complete


def strip_widget_views(nb: dict) -> int:
    """Save each widget output of ``nb`` (a notebook as a dict) as its ``text/plain`` fallback.

    The widget view entry (``application/vnd.jupyter.widget-view+json``) is dropped, the
    output keeps its ``text/plain`` (a rotlab explorer's "<...: run this cell to see it ...>"
    line) and is marked ``metadata.rotlab_widget``; the notebook's saved widget state
    (``metadata.widgets``) goes too. Changes ``nb`` in place; returns how many outputs changed.

    >>> nb = {"metadata": {}, "cells": [{"cell_type": "code", "source": "", "outputs": [
    ...     {"output_type": "display_data", "metadata": {},
    ...      "data": {"text/plain": "<run this cell to see it>", WIDGET_VIEW: {"model_id": "f00"}}}]}]}
    >>> strip_widget_views(nb), nb["cells"][0]["outputs"][0]
    (1, {'output_type': 'display_data', 'metadata': {'rotlab_widget': True}, 'data': {'text/plain': '<run this cell to see it>'}})
    """
    n = 0
    meta_nb = nb.get("metadata")
    if isinstance(meta_nb, dict):
        meta_nb.pop("widgets", None)
    for cell in nb.get("cells", []):
        if not isinstance(cell, dict) or cell.get("cell_type") != "code":
            continue
        for out in cell.get("outputs") or []:
            data = out.get("data") if isinstance(out, dict) else None
            if not isinstance(data, dict) or WIDGET_VIEW not in data:
                continue
            del data[WIDGET_VIEW]
            meta = out.get("metadata")
            if not isinstance(meta, dict):
                meta = out["metadata"] = {}
            meta.pop(WIDGET_VIEW, None)
            data.setdefault("text/plain", "(a widget: run this cell to see it)")
            meta[WIDGET_MARK] = True
            n += 1
    return n


def pre_save_hook(model: dict, path: str = "", contents_manager=None, **kwargs) -> None:
    """A Jupyter server's ``ContentsManager.pre_save_hook``: a notebook is saved without widget views.

    ``make lab`` passes ``--ContentsManager.pre_save_hook=rotlab.learner_copy.pre_save_hook``, so
    a learner's notebook reopens showing each widget's "run this cell to see it" line, not "Error
    displaying widget: model not found" (:func:`strip_widget_views`). Only the file changes: the
    open notebook in the browser keeps its live widgets.
    """
    if model.get("type") == "notebook" and isinstance(model.get("content"), dict):
        strip_widget_views(model["content"])


def _strip_saved_views(path: Path) -> bool:
    """Strip the widget views a notebook of the copy was saved with before :func:`pre_save_hook`; True if any."""
    nb = _read(path)
    if nb is None:
        return False
    had_state = isinstance(nb.get("metadata"), dict) and "widgets" in nb["metadata"]
    if not strip_widget_views(nb) and not had_state:
        return False
    _write(path, nb)
    return True


def update(course: Path | str, into: Path | str, *, when: str | None = None) -> list[Change]:
    """Make or bring up to date the learner's copy ``into`` of the course at ``course``.

    Parameters
    ----------
    course : path
        The course folder (a clone of the repository), holding :data:`COURSE_FOLDERS`.
    into : path
        The learner's copy (made if missing). The course's files are only read.
    when : str, optional
        The date-time part of the name of a kept file (default: now, ``YYYYMMDD-HHMMSS``).

    Returns
    -------
    list of Change
        One per file written, in path order; files left alone are not listed.

    Raises
    ------
    FileNotFoundError
        If ``course`` holds none of the course folders.
    ValueError
        If ``into`` is one of the course folders themselves.
    """
    course, into = Path(course).resolve(), Path(into).resolve()
    sources = [p for d in COURSE_FOLDERS for p in sorted((course / d).glob("*.ipynb"))]
    if not sources:
        raise FileNotFoundError(f"{course} holds no course notebooks (looked in {', '.join(COURSE_FOLDERS)}/)")
    if any(into == course / d or (course / d) in into.parents for d in COURSE_FOLDERS):
        raise ValueError(f"the learner's copy {into} cannot be inside the course's own folders")
    when = when or _dt.datetime.now().strftime("%Y%m%d-%H%M%S")
    record_path = into / RECORD
    record = (_read_record(record_path) or {}).get("files", {})
    changes: list[Change] = []
    for src in sources:
        rel = src.relative_to(course).as_posix()
        new = _read(src)
        if new is None:
            raise ValueError(f"{src} is not a notebook (JSON with cells)")
        new_cells = _cells(new)
        dest = into / rel
        base_cells = record.get(rel)
        if not dest.exists():
            _copy_file(src, dest)
            changes.append(Change(rel, "added"))
        elif base_cells == new_cells:
            if _strip_saved_views(dest):  # saved with widget views by a server without pre_save_hook
                changes.append(Change(rel, "cleaned"))
            continue  # the course did not change it: the copy is the learner's
        else:
            mine = _read(dest)
            if mine is not None and _cells(_without_empty_added(mine, new_cells)) == new_cells:
                if _strip_saved_views(dest):  # already the new version's sources: nothing to carry, outputs stay
                    changes.append(Change(rel, "cleaned"))
            elif (mine is not None and base_cells is not None
                  and _cells(_without_empty_added(mine, base_cells)) == base_cells):
                _copy_file(src, dest)  # never edited (outputs do not count)
                changes.append(Change(rel, "updated"))
            elif mine is not None and base_cells is not None:
                merged, carried, complete = _merge(new, _without_empty_added(mine, base_cells), base_cells)
                kept = None
                if not complete:
                    kept = _beside(dest, when)
                    os.replace(dest, kept)
                _write(dest, merged)
                what = "merged" if complete else "kept"
                changes.append(Change(rel, what, kept and kept.relative_to(into).as_posix(), carried))
            else:  # unreadable, or no record of what the learner was given: keep it whole
                kept = _beside(dest, when)
                os.replace(dest, kept)
                _copy_file(src, dest)
                changes.append(Change(rel, "kept", kept.relative_to(into).as_posix()))
        record[rel] = new_cells
    into.mkdir(parents=True, exist_ok=True)
    tmp = record_path.with_name(RECORD + ".tmp")
    tmp.write_text(json.dumps({"version": 1, "course": str(course), "files": record}, indent=1) + "\n",
                   encoding="utf-8")
    os.replace(tmp, record_path)
    return changes


def _read_record(path: Path) -> dict | None:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) and isinstance(data.get("files"), dict) else None


def _sign(paths: list[Path]) -> None:
    """Mark the notebooks written as trusted (``jupyter trust``), where nbformat is installed."""
    try:
        from nbformat import read
        from nbformat.sign import NotebookNotary
    except ImportError:  # pragma: no cover - nbformat comes with JupyterLab
        return
    notary = NotebookNotary()
    for path in paths:
        notary.sign(read(path, as_version=4))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m rotlab.learner_copy",
        description="Make, or bring up to date, your own copy of the course (what `make lab` serves).")
    parser.add_argument("--course", default=".", help="the course folder (a clone of rotlab; default: .)")
    parser.add_argument("--into", default="my-course", help="your copy (default: my-course)")
    parser.add_argument("--no-sign", action="store_true", help="do not mark the written notebooks as trusted")
    args = parser.parse_args(argv)
    into = Path(args.into)
    first = not (into / RECORD).exists()
    try:
        changes = update(args.course, into)
    except (FileNotFoundError, ValueError) as e:
        print(f"rotlab.learner_copy: {e}", file=sys.stderr)
        return 2
    if not args.no_sign:
        _sign([into / c.path for c in changes])
    if first:
        print(f"Made your own copy of the course in {args.into}/ ({', '.join(f + '/' for f in COURSE_FOLDERS)}): "
              "JupyterLab saves your work there; the course's own files stay as they came.")
    else:
        for c in changes:
            print(c.line(args.into))
        if not changes:
            print(f"Your copy {args.into}/ is up to date with the course.")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
