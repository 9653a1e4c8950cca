"""Shared pieces of the plotting scripts (plot_gauge.py, plot_displacement.py,
plot_floating.py).

Reading CSV files with a header, with one clear error line per bad input (file, line,
column, what was expected), and writing a figure as PNG and PDF. Debian's python3 with
python3-matplotlib and python3-numpy only.
"""

import csv
import math
import os
import sys

EXIT_BAD_INPUT = 2


class InputError(Exception):
    """Bad input: the message names the file (and line or column) and what was expected."""


class Table:
    """A CSV file read whole: its header and its data rows with their line numbers."""

    def __init__(self, path, header, rows):
        self.path = path
        self.header = header
        self.rows = rows  # list of (line_number, [cells])

    def find(self, name):
        """The column called name, with or without its unit: 'cx' finds 'cx [m]' (and the
        older style 'cx[m]')."""
        for column in self.header:
            if column == name or column.split("[")[0].rstrip() == name:
                return column
        raise InputError(f"{self.path}: no column '{name}'; available: "
                         + ", ".join(f"'{c}'" for c in self.header))

    def require(self, column):
        if column not in self.header:
            raise InputError(f"{self.path}: no column '{column}'; available: "
                             + ", ".join(f"'{c}'" for c in self.header))
        return self.header.index(column)

    def strings(self, column):
        i = self.require(column)
        return [cells[i] for _, cells in self.rows]

    def numbers(self, column):
        """The column as floats; a cell that is not a number is an error at file:line."""
        i = self.require(column)
        values = []
        for line, cells in self.rows:
            try:
                value = float(cells[i])
            except ValueError:
                raise InputError(f"{self.path}:{line}: column '{column}': '{cells[i]}' "
                                 "is not a number") from None
            if not math.isfinite(value):
                raise InputError(f"{self.path}:{line}: column '{column}': '{cells[i]}' "
                                 "is not a finite number")
            values.append(value)
        if not values:
            raise InputError(f"{self.path}: column '{column}' has no data rows")
        return values


def read_table(path):
    """Reads a CSV file whose first non-comment line is the header.

    Blank lines and lines starting with '#' are skipped (experiment files often carry
    notes); every data row must have as many fields as the header.
    """
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file (expected a CSV file with a header line)")
    try:
        with open(path, newline="", encoding="utf-8-sig") as f:
            lines = [(n, text) for n, text in enumerate(f, start=1)
                     if text.strip() and not text.lstrip().startswith("#")]
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a text file (expected a CSV file)") from None
    if not lines:
        raise InputError(f"{path}: empty file (expected a CSV header line)")
    parsed = list(csv.reader(text for _, text in lines))
    header = [name.strip() for name in parsed[0]]
    rows = []
    for (line, _), cells in zip(lines[1:], parsed[1:]):
        if len(cells) != len(header):
            raise InputError(f"{path}:{line}: {len(cells)} fields, the header has "
                             f"{len(header)} ({', '.join(header)})")
        rows.append((line, [c.strip() for c in cells]))
    return Table(path, header, rows)


def still_level(values):
    """A record's level before its wave (as `surge post compare --zero mean-before-peak`):
    the mean of the samples before the first that rises above v0 + 10 % of (peak - v0),
    v0 the first sample; at least the first sample."""
    first, peak = values[0], max(values)
    rise = first + 0.1 * (peak - first)
    before = [values[0]]
    for value in values[1:]:
        if value > rise:
            break
        before.append(value)
    return sum(before) / len(before)


def add_title_and_output(parser):
    """The options every plot script shares: --title and -o/--output (see output_paths)."""
    parser.add_argument("--title", help="figure title (default: none)")
    parser.add_argument("-o", "--output", required=True, metavar="OUT",
                        help="output: OUT.png and OUT.pdf, or exactly OUT if it ends in .png/.pdf")


def output_paths(out):
    """-o OUT: exactly OUT if it ends in .png or .pdf, else OUT.png and OUT.pdf."""
    if out.lower().endswith((".png", ".pdf")):
        paths = [out]
    else:
        paths = [out + ".png", out + ".pdf"]
    folder = os.path.dirname(os.path.abspath(out))
    if not os.path.isdir(folder):
        raise InputError(f"{out}: folder {folder} does not exist (expected -o in an "
                         "existing folder)")
    return paths


def save_figure(figure, out):
    paths = output_paths(out)
    for path in paths:
        figure.savefig(path, dpi=150, bbox_inches="tight")
    print("wrote " + ", ".join(paths))


def run_main(main, program):
    """Runs main(); an InputError becomes one line on stderr and exit code 2."""
    try:
        main()
    except InputError as error:
        print(f"{program}: error: {error}", file=sys.stderr)
        sys.exit(EXIT_BAD_INPUT)
