"""The chapters show their figures through ``plotting.figure_png`` in a real kernel (issue 9: render time).

The inline backend registers its own PNG formatter when matplotlib loads it, lazily; ``use_book_display``
must load it first, or the inline backend's formatter silently wins. Only a real kernel shows this.
"""

import nbformat
from nbclient import NotebookClient


def test_use_book_display_wins_over_the_inline_backend_in_a_kernel():
    nb = nbformat.v4.new_notebook()
    nb.cells = [
        nbformat.v4.new_code_cell("import matplotlib.pyplot as plt\n"
                                  "from suspension_lib.book.plotting import use_book_display\n"
                                  "use_book_display()"),
        nbformat.v4.new_code_cell("fig, ax = plt.subplots(layout='constrained')\n"
                                  "ax.loglog([1.0, 1e4], [1.0, 1e4])"),
        nbformat.v4.new_code_cell("print(type(ax.xaxis.get_major_formatter()).__name__)"),
    ]
    NotebookClient(nb, timeout=120, kernel_name="python3").execute()
    shown = nb.cells[1].outputs
    assert any("image/png" in out.get("data", {}) for out in shown), shown
    assert nb.cells[2].outputs[0]["text"].strip() == "FuncFormatter"   # the figure went through figure_png


def test_one_pass_png_is_savefigs_png_byte_for_byte():
    """``figure_png`` draws a constrained-layout figure once instead of twice; the bytes must not change."""
    import io

    import matplotlib
    import matplotlib.pyplot as plt
    import numpy as np

    from suspension_lib.book.plotting import figure_png, lighten_log_ticks

    def figures():
        fig, axes = plt.subplots(2, 2, layout="constrained", figsize=(6.8, 5.0))
        f = np.logspace(-1, 3, 200)
        for k, ax in enumerate(axes.flat):
            ax.loglog(f, 1 / (1 + (f / (k + 1)) ** 2), label=f"curve {k}")
            ax.set_title(f"panel {k}")
            ax.legend()
        fig.suptitle("a constrained layout")
        yield fig
        fig, ax = plt.subplots()                    # no layout engine at all
        ax.plot([0, 1], [1, 0])
        ax.set_xlabel("x (m)")
        yield fig

    for dpi in (80, None):
        for fig in figures():
            ours = figure_png(fig, dpi=dpi, bbox_inches=None)
            buffer = io.BytesIO()
            lighten_log_ticks(fig).savefig(buffer, format="png", dpi=dpi, bbox_inches=None)
            assert ours == buffer.getvalue()
            assert isinstance(fig.canvas, type(plt.figure().canvas))    # the figure's own canvas is back
            plt.close("all")
    with matplotlib.rc_context({"savefig.facecolor": "red"}):       # savefig's own path where it differs
        fig, ax = plt.subplots(layout="constrained")
        buffer = io.BytesIO()
        fig.savefig(buffer, format="png", dpi=50)
        assert figure_png(fig, dpi=50, bbox_inches=None) == buffer.getvalue()
        plt.close("all")
