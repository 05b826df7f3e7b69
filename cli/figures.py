"""Figure files of the command line: the accepted types and the one writer for them.

No matplotlib at import: the figure is built by the caller and takes its title from
:func:`figure_title` (wrapped to the figure's width); it is written through
:func:`flightmech_cli.output.open_output` (atomic, the umask's mode, inputs never overwritten).
"""

from __future__ import annotations

FIGURE_SUFFIXES = (".png", ".svg")


def check_figure(path: str, inputs: tuple, option: str) -> None:
    """A figure file that can be written, before anything is computed (exit 2 otherwise)."""
    from pathlib import Path

    from flightmech.errors import InputError, Problem

    from .output import check_outputs

    if Path(path).suffix.lower() not in FIGURE_SUFFIXES:
        raise InputError(
            Problem(f"unsupported figure type (expected a .png or .svg file, got {path!r})", option)
        )
    check_outputs({option: path}, inputs)


def figure_title(fig, text: str) -> None:
    """The figure's title (``suptitle``), wrapped between words so that no line is wider than the
    figure: every figure fm draws takes its title here, a long aircraft name and input
    description included (words are never broken: :func:`flightmech_cli.output.wrap`)."""
    from .output import wrap

    title = fig.suptitle(text)
    renderer = _renderer(fig)
    room = 0.96 * fig.bbox.width  # display units, as the text's extent
    chars = len(text)
    while chars > 8 and title.get_window_extent(renderer).width > room:
        chars = int(chars * 0.9)
        title.set_text("\n".join(wrap(text, chars)))


def _renderer(fig):
    """A renderer to measure text with: the figure's own canvas's, else an Agg canvas's (a figure
    built without one; saving it to any format later is unaffected)."""
    get = getattr(fig.canvas, "get_renderer", None)
    if get is None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        get = FigureCanvasAgg(fig).get_renderer
    return get()


def save_figure(fig, path: str, inputs: tuple, option: str) -> None:
    """The figure through the one writer, its format from the suffix; a line on stderr."""
    import sys
    from pathlib import Path

    from .output import open_output

    with open_output(path, inputs=inputs, option=option, binary=True) as fh:
        fig.savefig(fh, dpi=110, format=Path(path).suffix.lower().lstrip("."))
    print(f"figure written to {path}", file=sys.stderr)


def figure_svg(fig, prefix: str) -> str:
    """The figure as an inline ``<svg>`` element (for the HTML report): text kept as text, no
    XML prolog, every ``id`` (and reference to it) prefixed with ``prefix`` so that several
    figures live in one page, and the fixed size replaced by the view box (it scales)."""
    import io
    import re

    import matplotlib

    buf = io.StringIO()
    with matplotlib.rc_context({"svg.fonttype": "none", "svg.hashsalt": prefix}):
        fig.savefig(buf, format="svg")
    text = buf.getvalue()
    text = text[text.index("<svg") :]
    text = re.sub(r"<metadata>.*?</metadata>", "", text, flags=re.S)
    text = re.sub(r'\sid="([^"]+)"', rf' id="{prefix}-\1"', text)
    text = re.sub(r'(href=")#([^"]+)"', rf'\1#{prefix}-\2"', text)
    text = re.sub(r"url\(#([^)]+)\)", rf"url(#{prefix}-\1)", text)
    head_end = text.index(">")
    head = re.sub(r'\s(width|height)="[^"]*"', "", text[:head_end])
    head += f' role="img" class="figure" data-figure="{prefix}"'
    return head + text[head_end:]
