"""What the side-by-side comparison studies share: timing and tables."""
import html
import time

import numpy as np


def timed(build, repeats=3):
    """``(result of the last build(), median wall time in ms)`` over ``repeats`` runs."""
    times, out = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = build()
        times.append(time.perf_counter() - t0)
    return out, 1000.0 * float(np.median(times))


def markdown_table(header, rows):
    """A Markdown table of string cells."""
    lines = ["| %s |" % " | ".join(header), "|%s" % ("---|" * len(header))]
    lines += ["| %s |" % " | ".join(str(c) for c in row) for row in rows]
    return "\n".join(lines)


def html_table(header, rows):
    """An HTML table of string cells (escaped)."""
    head = "".join("<th>%s</th>" % html.escape(h) for h in header)
    body = "".join("<tr>%s</tr>" % "".join("<td>%s</td>" % html.escape(str(c)) for c in row)
                   for row in rows)
    return "<table><tr>%s</tr>%s</table>" % (head, body)
