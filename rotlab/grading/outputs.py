r"""Outputs in bytes: what a learner's kernel prints or displays cannot fill the grader's memory or its files.

nbgrader's ``LimitOutput`` counts lines of stream output; a cell that displays 100 MB of HTML
(or any other MIME type) passes it untouched, into nbgrader's process, the autograded
notebook, the feedback page and the formgrader. Here every output counts, in bytes, whatever
its MIME type, at three places:

* on the wire (:class:`BoundedKernelClient`, the client of the kernel that
  :class:`~rotlab.grading.preprocessors.GradeOutsideKernel` runs): a message part over
  :data:`MAX_MESSAGE_BYTES` is refused by ZeroMQ itself before it is allocated (the kernel's
  output channel then closes, and the grader stops the notebook there, flagged); a whole
  message over it, or one that is not a well-formed Jupyter message, is dropped unread;
* while the notebook runs (:meth:`OutputBudget.process_message`): once the outputs of the
  notebook pass :data:`MAX_OUTPUT_BYTES`, the cell's further output is dropped and a note says
  so in its place;
* in the notebook written (:class:`LimitOutputBytes`, after ``GradeOutsideKernel`` in autograde
  and in ``generate_feedback``): the outputs past the cap, in notebook order, are replaced by
  the same note, and the notebook is flagged for a person (``rotlab_grading`` flags).

>>> import nbformat
>>> nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("x", outputs=[
...     nbformat.v4.new_output("display_data", data={"text/html": "<p>" + "x" * 100 + "</p>"})])])
>>> nb, _ = LimitOutputBytes(max_bytes=50).preprocess(nb, {})
>>> nb.cells[0].outputs[0].text.startswith("[output cut by the grader")
True
>>> nb.metadata.rotlab_grading["flags"]
['outputs over 50 bytes: cut from cell 1 on']
"""

from __future__ import annotations

import json

import nbformat
import zmq
import zmq.asyncio
from jupyter_client.asynchronous.client import AsyncKernelClient
from jupyter_client.channels import AsyncZMQSocketChannel
from nbconvert.preprocessors import Preprocessor
from traitlets import Bool, HasTraits, Integer, Type

__all__ = ["MAX_OUTPUT_BYTES", "MAX_MESSAGE_BYTES", "BoundedKernelClient", "OutputBudget", "LimitOutputBytes",
           "cut_note", "output_bytes"]

#: Bytes of output (every MIME type, widget state included) one notebook keeps: an honest exercise
#: notebook has well under 1 MB (a few figures).
MAX_OUTPUT_BYTES = 8_000_000
#: Bytes of one message from the kernel (ZeroMQ refuses a larger message part before allocating it).
MAX_MESSAGE_BYTES = 16_000_000
#: Messages ZeroMQ queues for the grader on each channel (the kernel's side holds the rest).
RECEIVE_QUEUE = 32


def cut_note(limit: int) -> str:
    """The note that stands where a cell's output was cut."""
    return (f"[output cut by the grader: this notebook's outputs passed {limit:,} bytes, or one message passed "
            f"{MAX_MESSAGE_BYTES:,}; the rest of this cell's output is not kept]\n")


def output_bytes(output) -> int:
    """The size of one output as JSON (every MIME type, metadata included)."""
    return len(json.dumps(output, separators=(",", ":"), ensure_ascii=False))


class BoundedChannel(AsyncZMQSocketChannel):
    """A kernel channel that drops (and counts) a message over :data:`MAX_MESSAGE_BYTES` or malformed."""

    def __init__(self, socket, session, loop=None):
        super().__init__(socket, session, loop)
        self.dropped: list = []  # (bytes, why) of each message dropped unread

    async def _recv(self, **kwargs):
        while True:
            frames = await self.socket.recv_multipart(copy=False)  # zero-copy: ZeroMQ's own buffers
            size = sum(len(f) for f in frames)
            if size > MAX_MESSAGE_BYTES:
                self.dropped.append((size, f"a message of {size:,} bytes"))
                continue
            try:
                _, smsg = self.session.feed_identities([f.bytes for f in frames])
                return self.session.deserialize(smsg)
            except (ValueError, TypeError, KeyError, RecursionError, MemoryError) as exc:
                self.dropped.append((size, f"a malformed message ({type(exc).__name__})"))


class BoundedKernelClient(AsyncKernelClient):
    """The grader's client of a learner's kernel: bounded messages (see the module docstring)."""

    shell_channel_class = Type(BoundedChannel)
    iopub_channel_class = Type(BoundedChannel)

    def _context_default(self):
        self._created_context = True
        ctx = zmq.asyncio.Context()
        ctx.setsockopt(zmq.MAXMSGSIZE, MAX_MESSAGE_BYTES)
        ctx.setsockopt(zmq.RCVHWM, RECEIVE_QUEUE)
        return ctx

    def dropped(self) -> list:
        out = []
        for channel in (self._iopub_channel, self._shell_channel):
            out += list(getattr(channel, "dropped", ()) or ())
        return out


class OutputBudget(HasTraits):
    """Mixin for an nbclient ``NotebookClient``: the notebook's outputs stop at ``max_output_bytes``.

    Every message of a cell but its status counts (outputs, display updates, widget messages); once
    the total passes the cap, the message is dropped before nbclient stores it, and the cell gets one
    note saying so. :meth:`output_flags` gives the reason to flag the notebook with.
    """

    max_output_bytes = Integer(MAX_OUTPUT_BYTES, help="Bytes of output one notebook keeps (every MIME type)").tag(
        config=True)

    def reset_output_budget(self) -> None:
        self._output_spent, self._output_cut_at = 0, None

    def process_message(self, msg, cell, cell_index):
        if msg.get("msg_type") not in ("status", "execute_input"):
            spent = getattr(self, "_output_spent", 0) + _message_bytes(msg)
            self._output_spent = spent
            if spent > self.max_output_bytes:
                if getattr(self, "_output_cut_at", None) is None:
                    self._output_cut_at = cell_index
                if not any(o.get("name") == "stderr" and o.get("text", "").startswith("[output cut by the grader")
                           for o in cell.outputs[-1:]):
                    cell.outputs.append(nbformat.v4.new_output("stream", name="stderr",
                                                               text=cut_note(self.max_output_bytes)))
                return None
        return super().process_message(msg, cell, cell_index)

    def output_flags(self) -> list:
        out = []
        if getattr(self, "_output_cut_at", None) is not None:
            out.append(f"outputs over {self.max_output_bytes:,} bytes: cut from cell {self._output_cut_at + 1} on")
        dropped = self.kc.dropped() if self.kc is not None and hasattr(self.kc, "dropped") else []
        if dropped:
            out.append(f"the kernel sent {len(dropped)} message(s) the grader dropped unread ({dropped[0][1]})")
        return out


def _message_bytes(msg) -> int:
    """The size of a message's content and buffers (its JSON, as it came)."""
    try:
        size = len(json.dumps(msg.get("content"), separators=(",", ":"), ensure_ascii=False, default=str))
    except (TypeError, ValueError, RecursionError):
        size = MAX_MESSAGE_BYTES
    return size + sum(len(b) for b in msg.get("buffers") or ())


class LimitOutputBytes(Preprocessor):
    """Outputs past ``max_bytes`` in all (every MIME type), in notebook order, cut and the notebook flagged.

    Check cells (nbgrader ``grade`` cells) are left whole: their outputs are the grader's verdict, which
    nbgrader's ``SaveAutoGrades`` reads. In autograde after ``SaveAutoGrades`` and before ``FlagTampering``
    (``GradeOutsideKernel`` keeps the same budget while the notebook runs), and in ``generate_feedback``: the autograded notebook, the feedback page and the formgrader's page stay small.
    The notebook's saved widget state counts too (it is dropped when over).
    """

    enabled = Bool(True, help="nbconvert's preprocessors are off by default; this one is on where it is listed").tag(
        config=True)
    max_bytes = Integer(MAX_OUTPUT_BYTES, help="Bytes of output one notebook keeps (every MIME type)").tag(config=True)

    def preprocess(self, nb, resources):
        spent, cut_at = 0, None
        for index, cell in enumerate(nb.cells):
            # a check cell's outputs are the grader's verdict (GradeOutsideKernel wrote them; nbgrader's points
            # read them): never cut, and not counted
            if cell.cell_type != "code" or (cell.get("metadata", {}).get("nbgrader") or {}).get("grade"):
                continue
            kept = []
            for out in cell.get("outputs", []):
                if cut_at is None:
                    spent += output_bytes(out)
                    if spent > self.max_bytes:
                        cut_at = index
                if cut_at is None:
                    kept.append(out)
                elif not kept or kept[-1].get("text") != cut_note(self.max_bytes):
                    kept.append(nbformat.v4.new_output("stream", name="stderr", text=cut_note(self.max_bytes)))
            cell.outputs = kept
        widgets = nb.metadata.get("widgets")
        if widgets is not None and spent + output_bytes(widgets) > self.max_bytes:
            del nb.metadata["widgets"]
            cut_at = len(nb.cells) - 1 if cut_at is None else cut_at
        if cut_at is not None:
            grading = nb.metadata.setdefault("rotlab_grading", {})
            flags = grading.setdefault("flags", [])
            flag = f"outputs over {self.max_bytes:,} bytes: cut from cell {cut_at + 1} on"
            if not any(f.startswith(f"outputs over {self.max_bytes:,} bytes") for f in flags):
                flags.append(flag)
        return nb, resources
