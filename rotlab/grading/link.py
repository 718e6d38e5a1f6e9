"""The grader's requests to its agent in a learner's kernel, and how their answers are read.

:class:`KernelLink` sends each request through ``user_expressions`` (no cell runs for it) over a kernel
client's shell channel, and reads what comes back as a string literal only, within a byte budget per
notebook. :mod:`rotlab.grading.preprocessors` uses it for the notebook's kernel and
:mod:`rotlab.grading.second_run` for the second one.
"""

from __future__ import annotations

import ast
import re

from .judge import GraderError

__all__ = ["KernelLink", "MAX_ANSWER_BYTES"]

#: Bytes of answers the grader reads from one notebook's kernel, in all (an honest notebook sends a few kB).
MAX_ANSWER_BYTES = 16_000_000
#: The text/plain repr of a str, as IPython gives it: string literals only, maybe split over lines in parentheses
#: (possessive quantifiers: no backtracking, whatever the text).
_STR_REPR = re.compile(r"""\(?\s*+(?:(?:'[^'\\\n]*+(?:\\.[^'\\\n]*+)*+'|"[^"\\\n]*+(?:\\.[^"\\\n]*+)*+")\s*+)++\)?""")


class KernelLink:
    """Requests to the agent in the kernel through ``user_expressions``: no cell runs for them.

    What comes back is read as a string literal only (never another Python expression), and at most
    :data:`MAX_ANSWER_BYTES` in all per notebook: past that, every request is a :class:`GraderError`.
    """

    def __init__(self, client, name):
        self.client, self.name = client, name
        self.received = 0

    def request(self, method: str, text: str) -> str:
        if self.received > MAX_ANSWER_BYTES:
            raise GraderError(f"the kernel's answers passed {MAX_ANSWER_BYTES:,} bytes in all")
        expr = f"{self.name}.{method}({text!r})"
        msg_id = self.client.kc.execute("", silent=True, store_history=False, user_expressions={"r": expr},
                                        allow_stdin=False)
        reply = self.client.wait_for_reply(msg_id)
        if reply is None:
            raise GraderError("the kernel did not answer in time")
        content = reply.get("content", {})
        if content.get("status") != "ok":
            raise GraderError(f"the kernel could not run the grader's request ({content.get('ename')}: "
                              f"{content.get('evalue')})")
        r = content.get("user_expressions", {}).get("r", {})
        if r.get("status") != "ok":
            raise GraderError(f"the grader's agent is missing or broken in the kernel ({r.get('ename')}: "
                              f"{r.get('evalue')})")
        try:
            literal = r["data"]["text/plain"]
            if not isinstance(literal, str) or not _STR_REPR.fullmatch(literal):
                raise ValueError("not a string literal")
            self.received += len(literal)
            text = ast.literal_eval(literal)
        except (KeyError, ValueError, SyntaxError, TypeError, MemoryError, RecursionError):
            raise GraderError("the kernel's answer was not plain text") from None
        if not isinstance(text, str):
            raise GraderError("the kernel's answer was not plain text")
        return text
