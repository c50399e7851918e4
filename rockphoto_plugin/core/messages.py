"""Messages the engine gives the user: English text that carries its template.

A :class:`Message` is a ``str`` (its English text, so it prints, joins, is
compared and written to files as before) that also keeps the template it was
made from and the values put into it.  The desktop and Processing translate it
at the edge by its template (:meth:`Message.render` with Qt's
``QCoreApplication.translate``); nothing has to recognise the English text
again.

Templates are marked with :func:`QT_TRANSLATE_NOOP` in the context
``"EngineMessages"``: ``pylupdate5`` reads that call in the engine's own
sources (it knows the name), while the engine imports no Qt::

    from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP

    warnings.append(Message(QT_TRANSLATE_NOOP("EngineMessages",
                                              "photo '{photo}' has only {n} target(s)"),
                            photo=name, n=k))

(the name must be ``QT_TRANSLATE_NOOP`` itself, not an alias, and the
template a string literal — adjacent literals are joined — for pylupdate5
to find it; ``tests/core/test_engine_message_sources.py`` checks both).

Templates use :meth:`str.format` fields (``{n}``, ``{sigma0:.1f}``); a
translation keeps every field.  A value may itself be a :class:`Message`
(translated in turn) or a :class:`MessageList` (each item translated, joined).
:meth:`to_dict` / :meth:`from_dict` keep a message in JSON (summary files, the
site store) so that a stored run's warnings are still translated when read back.
"""

import math

CONTEXT = "EngineMessages"


def QT_TRANSLATE_NOOP(context, text):      # noqa: N802  (the name pylupdate5 knows)
    """Marks ``text`` for translation in ``context``; returns it unchanged."""
    return text


def _english(context, text):
    return text


def _render_value(value, translate):
    if isinstance(value, (Message, MessageList)):
        return value.render(translate)
    return value


def _value_to_json(value):
    if isinstance(value, (Message, MessageList)):
        return value.to_dict()
    if hasattr(value, "item") and not isinstance(value, str):     # a numpy scalar
        try:
            value = value.item()
        except (TypeError, ValueError):
            pass
    if isinstance(value, float) and not math.isfinite(value):    # JSON has no NaN
        return {"number": repr(value)}
    if isinstance(value, (str, int, float, bool)) or value is None:
        return value
    return str(value)


def _value_from_json(value):
    if isinstance(value, dict) and "number" in value:
        return float(value["number"])
    if isinstance(value, dict) and "template" in value:
        return Message.from_dict(value)
    if isinstance(value, dict) and "items" in value:
        return MessageList.from_dict(value)
    return value


class Message(str):
    """English text of ``template`` filled with ``values``; see the module."""

    def __new__(cls, template, **values):
        text = template.format(**values)
        self = super().__new__(cls, text)
        self.template = template
        self.values = values
        return self

    def __reduce__(self):                  # pickles (process pools) keep the template
        return (_rebuild, (self.template, self.values))

    def render(self, translate=_english):
        """The message in the language of ``translate(context, text)``; a
        translation that does not fit the values falls back to English."""
        values = {k: _render_value(v, translate) for k, v in self.values.items()}
        try:
            return translate(CONTEXT, self.template).format(**values)
        except (KeyError, IndexError, ValueError):
            return self.template.format(**values)

    def to_dict(self):
        return {"text": str(self), "template": self.template,
                "values": {k: _value_to_json(v) for k, v in self.values.items()}}

    @classmethod
    def from_dict(cls, data):
        """A message read back from :meth:`to_dict`; plain text stays text."""
        if isinstance(data, str):
            return data
        try:
            return cls(data["template"],
                       **{k: _value_from_json(v) for k, v in data.get("values", {}).items()})
        except (KeyError, IndexError, ValueError, TypeError):
            return data.get("text", "")


def _rebuild(template, values):
    return Message(template, **values)


class MessageList(str):
    """Messages joined by ``sep`` (``"; "`` by default), each translated."""

    def __new__(cls, items, sep="; "):
        items = list(items)
        self = super().__new__(cls, sep.join(str(i) for i in items))
        self.items = items
        self.sep = sep
        return self

    def __reduce__(self):
        return (MessageList, (self.items, self.sep))

    def render(self, translate=_english):
        return self.sep.join(str(_render_value(i, translate)) for i in self.items)

    def to_dict(self):
        return {"items": [_value_to_json(i) for i in self.items], "sep": self.sep}

    @classmethod
    def from_dict(cls, data):
        return cls([_value_from_json(i) for i in data.get("items", [])], data.get("sep", "; "))


def message_of(exc):
    """The message an exception carries: its :class:`Message` (an engine
    error made from one; an :class:`~.errors.InputError` with its place),
    else its text."""
    carried = getattr(exc, "message", None)
    if isinstance(carried, (Message, MessageList)):
        return carried
    args = getattr(exc, "args", ())
    if len(args) == 1 and isinstance(args[0], (Message, MessageList)):
        return args[0]
    return str(exc)


def render(message, translate=_english):
    """Any message (a :class:`Message`, an exception carrying one, or plain
    text) in the language of ``translate``; plain text is shown as it is."""
    if isinstance(message, BaseException):
        message = message_of(message)
    if isinstance(message, (Message, MessageList)):
        return message.render(translate)
    return str(message)


def to_json(message):
    """A message for a JSON file: :meth:`Message.to_dict` (plain text stays
    text)."""
    if isinstance(message, (Message, MessageList)):
        return message.to_dict()
    return str(message)


def from_json(data):
    """A message read back from :func:`to_json`."""
    if isinstance(data, dict) and "items" in data:
        return MessageList.from_dict(data)
    return Message.from_dict(data)


#: the key beside a stored ``warnings`` list that keeps their templates
STORED = "warnings_i18n"


def with_templates(data):
    """``data`` (a dict) for a JSON file: its ``warnings`` (English text, as
    before) and beside them ``warnings_i18n``, each warning's
    :func:`to_json`, so that a stored result is still translated when read
    back (:func:`stored_warnings`).  Nested dicts likewise."""
    if not isinstance(data, dict):
        return data
    out = {k: with_templates(v) if isinstance(v, dict) else v for k, v in data.items()}
    warnings = data.get("warnings")
    if isinstance(warnings, (list, tuple)) and \
            any(isinstance(w, (Message, MessageList)) for w in warnings):
        out[STORED] = [to_json(w) for w in warnings]
    return out


def stored_warnings(data):
    """The warnings of a dict read from JSON: the messages of
    ``warnings_i18n`` when it matches ``warnings``, else the English text."""
    warnings = list((data or {}).get("warnings") or [])
    stored = (data or {}).get(STORED)
    if isinstance(stored, list) and len(stored) == len(warnings):
        return [from_json(w) for w in stored]
    return warnings
