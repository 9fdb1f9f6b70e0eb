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
