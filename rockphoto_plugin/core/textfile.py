"""Decoding the text files a surveyor brings (total-station CSV and SIMA,
control points, scale bars): UTF-8 with or without a byte-order mark, or
Shift_JIS as Japanese office and survey software writes it (CP932, the
Windows superset).  One function for every reader, so all of them accept the
same files.

A file that is valid UTF-8 is read as UTF-8 (a CP932 text with kana or kanji
is practically never valid UTF-8, while the reverse is common); anything
else is tried as CP932.  The encoding used is said on the ``rockphoto`` log
(INFO for Shift_JIS: the command line prints it, the desktop writes it to
the RockPhoto log) and returned, for messages and reports.

Files meant to be opened in Excel are written UTF-8 *with* a BOM
(:data:`EXCEL_CSV`): Excel reads UTF-8 only with it, and every reader here
skips it.
"""
import logging
from dataclasses import dataclass

from .errors import InputError
from .messages import Message, QT_TRANSLATE_NOOP
from .input_paths import check_regular_file

LOG = logging.getLogger("rockphoto")

#: encoding of the CSV outputs a surveyor opens in a spreadsheet
EXCEL_CSV = "utf-8-sig"

#: names said in the log and the messages
UTF8, UTF8_BOM, CP932 = "UTF-8", "UTF-8 (BOM)", "Shift_JIS (CP932)"


@dataclass
class DecodedText:
    text: str
    encoding: str          # UTF8, UTF8_BOM or CP932


def decode_bytes(data, path=None):
    """``data`` (bytes) as text: UTF-8 (BOM skipped), else CP932; an
    InputError naming ``path`` when it is neither."""
    if data.startswith(b"\xef\xbb\xbf"):
        try:
            return DecodedText(data[3:].decode("utf-8"), UTF8_BOM)
        except UnicodeDecodeError as exc:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "starts with a UTF-8 byte-order "
                                        "mark but is not UTF-8 text (byte {byte})"),
                                     byte=exc.start + 3), path=path) from None
    try:
        return DecodedText(data.decode("utf-8"), UTF8)
    except UnicodeDecodeError as exc:
        utf8_error = exc
    try:
        return DecodedText(data.decode("cp932"), CP932)
    except UnicodeDecodeError:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "neither UTF-8 nor Shift_JIS (CP932) "
                                    "text (byte {byte}: {reason})"),
                                 byte=utf8_error.start, reason=utf8_error.reason),
                         path=path) from None


def read_text(path, log=True):
    """The whole text of the file ``path``; see the module doc (``log``:
    say the encoding on the log).  A FIFO, a device or a folder is refused
    before it is opened (a FIFO would block)."""
    check_regular_file(path)
    try:
        with open(path, "rb") as fh:
            data = fh.read()
    except FileNotFoundError:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "file not found")),
                         path=path) from None
    except IsADirectoryError:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "is a folder, not a file")),
                         path=path) from None
    except OSError as exc:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "cannot read: {strerror}"),
                                 strerror=exc.strerror or str(exc)), path=path) from None
    decoded = decode_bytes(data, path)
    if log:
        log_encoding(path, decoded.encoding)
    return decoded


def log_encoding(path, encoding):
    """Say on the ``rockphoto`` log how ``path`` was decoded (INFO for
    Shift_JIS, DEBUG for UTF-8)."""
    msg = Message(QT_TRANSLATE_NOOP("EngineMessages", "{path}: read as {encoding}"), path=str(path),
                  encoding=encoding)
    LOG.log(logging.INFO if encoding == CP932 else logging.DEBUG, msg)
