"""Fill the unfinished entries of a Qt .ts file from a JSON {source: translation}
(the developer's helper after ``make i18n-update``; not part of the plugin).

    python tools/fill_ts.py i18n/rockphoto_ja.ts translations.json

Only entries marked ``type="unfinished"`` whose source is in the JSON are
filled; every other byte of the file stays as it is.  Prints the sources
still unfinished."""
import html
import json
import re
import sys


def fill(ts_path, mapping):
    text = open(ts_path, encoding="utf-8").read()
    pat = re.compile(r'(<source>)([^<]*)(</source>\s*(?:<comment>[^<]*</comment>\s*)?)'
                     r'<translation type="unfinished">([^<]*)</translation>')
    left = []

    def repl(m):
        src = html.unescape(m.group(2))
        if src in mapping:
            return "%s%s%s<translation>%s</translation>" % (
                m.group(1), m.group(2), m.group(3), html.escape(mapping[src], quote=False))
        left.append(src)
        return m.group(0)
    text = pat.sub(repl, text)
    open(ts_path, "w", encoding="utf-8").write(text)
    return left


if __name__ == "__main__":
    with open(sys.argv[2], encoding="utf-8") as fh:
        left = fill(sys.argv[1], json.load(fh))
    for s in left:
        print("unfinished:", s)
