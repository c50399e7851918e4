"""Text cells of the CSV files rockphoto writes, safe to open in a
spreadsheet: a name starting with ``=``, ``+``, ``-``, ``@`` (or a tab or
carriage return) would be run as a formula by Excel or LibreOffice (CSV
injection, OWASP).  Such a cell is written with a leading apostrophe, which
spreadsheets show as text and :func:`unescape` (used by the CSV readers)
removes again, so names go through rockphoto's files unchanged."""

FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")


def _is_number(text):
    try:
        float(text)
    except ValueError:
        return False
    return True


def spreadsheet_safe(cell):
    """``cell`` (any value) as written: text that a spreadsheet would take
    for a formula gets a leading apostrophe; numbers (``-1.5``) stay."""
    if isinstance(cell, str) and cell.startswith(FORMULA_STARTS) and not _is_number(cell):
        return "'" + cell
    return cell


def unescape(text):
    """The text of a cell written by :func:`spreadsheet_safe`."""
    if len(text) > 1 and text[0] == "'" and text[1:].startswith(FORMULA_STARTS) \
            and not _is_number(text[1:]):
        return text[1:]
    return text
