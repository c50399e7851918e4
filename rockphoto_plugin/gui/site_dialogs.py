"""Where a site lives (issue 19): the dialogs of the dock's *Open site…*,
*New site…* and *Copy site to…* (a GeoPackage file or a PostgreSQL
connection saved in QGIS, with the sites in its database), and the site's
properties (where it is stored, read-only or not, the photo root and this
computer's folder of the photos).  They only collect a site name; the dock
opens, creates or copies it."""
import os

from qgis.gui import QgsFileWidget
from qgis.PyQt.QtCore import QRegularExpression, Qt
from qgis.PyQt.QtGui import QRegularExpressionValidator
from qgis.PyQt.QtWidgets import (QComboBox, QDialog, QDialogButtonBox, QFormLayout, QLabel,
                                 QLineEdit, QListWidget, QListWidgetItem, QStackedWidget,
                                 QVBoxLayout, QWidget)

from rockphoto_plugin.app.site_names import (SITE_KEY, is_postgres_name, qgis_connection_of,
                                             qgis_connection_site, site_key, site_key_from)

from . import photo_roots
from .engine_messages import localize

OPEN, NEW, COPY = "open", "new", "copy"


def where_stored(dock_tr, name):
    """'connection › key' of a site in a QGIS connection, the masked URL of
    another PostgreSQL site, the file name of a GeoPackage."""
    connection = qgis_connection_of(name)
    if connection is not None:
        return "%s › %s" % (connection, site_key(name))
    return name if is_postgres_name(name) else os.path.basename(name)


class SiteDialog(QDialog):
    """A site to open, create or copy into: a GeoPackage file, or a site
    (key) in the database of a saved PostgreSQL connection.  ``connections``
    are the saved connections' names; ``files`` False leaves the GeoPackage
    out (copying a GeoPackage site into a database)."""

    def __init__(self, mode, connections, title="", files=True, parent=None):
        super().__init__(parent)
        self.mode = mode
        self.setWindowTitle({OPEN: self.tr("Open site"), NEW: self.tr("New site"),
                             COPY: self.tr("Copy site to")}[mode])
        self.setMinimumWidth(520)
        layout = QVBoxLayout(self)
        form = QFormLayout()
        self.place = QComboBox()
        if files:
            self.place.addItem(self.tr("GeoPackage file"), None)
        for name in connections:
            self.place.addItem(self.tr("PostgreSQL: {}").format(name), name)
        form.addRow(self.tr("Site in:"), self.place)
        layout.addLayout(form)

        self.pages = QStackedWidget()
        file_page = QWidget()
        ff = QFormLayout(file_page)
        ff.setContentsMargins(0, 0, 0, 0)
        self.file = QgsFileWidget()
        self.file.setFilter(self.tr("Site GeoPackage (*.gpkg)"))
        self.file.setStorageMode(QgsFileWidget.GetFile if mode == OPEN
                                 else QgsFileWidget.SaveFile)
        self.file.setConfirmOverwrite(False)
        ff.addRow(self.tr("File:"), self.file)
        self.pages.addWidget(file_page)

        db_page = QWidget()
        df = QFormLayout(db_page)
        df.setContentsMargins(0, 0, 0, 0)
        self.sites = QListWidget()
        self.sites.setMinimumHeight(140)
        self.sites.itemDoubleClicked.connect(lambda *_: self._accept_if_ready())
        df.addRow(self.tr("Sites in this database:") if mode == OPEN else
                  self.tr("Sites already there:"), self.sites)
        self.key = QLineEdit()
        self.key.setValidator(QRegularExpressionValidator(QRegularExpression(SITE_KEY.pattern)))
        self.key.setPlaceholderText(self.tr("letters, digits, _ or -, e.g. north_slope"))
        self.key.setText(site_key_from(title))
        self.title = QLineEdit(title)
        self.photo_root = QgsFileWidget()
        self.photo_root.setStorageMode(QgsFileWidget.GetDirectory)
        self.photo_root.setToolTip(self.tr("The shared folder of the site's photos as this "
                                           "computer sees it; photo paths are kept relative "
                                           "to it"))
        if mode != OPEN:
            df.addRow(self.tr("Site key:"), self.key)
            df.addRow(self.tr("Site name:"), self.title)
            df.addRow(self.tr("Photo root:"), self.photo_root)
        self.pages.addWidget(db_page)
        layout.addWidget(self.pages)
        if mode == NEW:
            self.file.fileChanged.connect(lambda path: self._title_from_file(path))

        self.status = QLabel()
        self.status.setWordWrap(True)
        self.status.setTextFormat(Qt.PlainText)
        self._note = ("", False)
        layout.addWidget(self.status)
        self.buttons = QDialogButtonBox(QDialogButtonBox.Ok | QDialogButtonBox.Cancel)
        self.buttons.button(QDialogButtonBox.Ok).setText(
            {OPEN: self.tr("Open"), NEW: self.tr("Create"), COPY: self.tr("Copy")}[mode])
        self.buttons.accepted.connect(self._accept_if_ready)
        self.buttons.rejected.connect(self.reject)
        layout.addWidget(self.buttons)
        self.place.currentIndexChanged.connect(lambda *_: self._place_changed())
        for signal in (self.key.textChanged, self.title.textChanged, self.file.fileChanged,
                       self.sites.currentItemChanged):
            signal.connect(lambda *_: self._check())
        self._place_changed()

    # -- the place ----------------------------------------------------------------------------
    def connection(self):
        """The chosen saved connection's name (None: a GeoPackage file)."""
        return self.place.currentData()

    def choose_connection(self, name):
        k = self.place.findData(name)
        if k >= 0:
            self.place.setCurrentIndex(k)
        return k >= 0

    def _place_changed(self):
        self.pages.setCurrentIndex(0 if self.connection() is None else 1)
        self.fill_sites()

    def fill_sites(self):
        """The sites in the chosen connection's database (through the
        store's own listing), or why they cannot be listed."""
        from rockphoto_plugin.app.postgis_store import list_sites
        from rockphoto_plugin.app.site_store import SiteError
        self.sites.clear()
        self._note = ("", False)         # what the listing said
        conn = self.connection()
        if conn is not None:
            try:
                rows = list_sites(qgis_connection_site(conn))
            except (SiteError, OSError) as exc:
                self._note = (localize(exc), True)
                rows = None
            for key, title in rows or []:
                item = QListWidgetItem("%s — %s" % (key, title) if title else key)
                item.setData(Qt.UserRole, key)
                self.sites.addItem(item)
            if rows == [] and self.mode == OPEN:
                self._note = (self.tr("This database holds no RockPhoto site yet: create one "
                                      "with New site… or Copy site to…."), False)
            if self.sites.count() and self.mode == OPEN:
                self.sites.setCurrentRow(0)
        self._check()

    def _say(self, text, error=False):
        self.status.setStyleSheet("color: #b00020" if error else "")
        self.status.setText(text)

    def _title_from_file(self, path):
        if path and not self.title.text():
            self.title.setText(os.path.splitext(os.path.basename(path))[0])

    # -- the answer ---------------------------------------------------------------------------
    def site_name(self):
        """The chosen site's name ('' while incomplete)."""
        conn = self.connection()
        if conn is None:
            path = self.file.filePath().strip()
            if path and self.mode != OPEN and not path.lower().endswith(".gpkg"):
                path += ".gpkg"
            return path
        if self.mode == OPEN:
            item = self.sites.currentItem()
            return qgis_connection_site(conn, item.data(Qt.UserRole)) if item else ""
        key = self.key.text().strip()
        return qgis_connection_site(conn, key) if SITE_KEY.match(key) else ""

    def site_title(self):
        return self.title.text().strip()

    def photo_folder(self):
        """The photo root given for a new site in a database ('' for none)."""
        return self.photo_root.filePath().strip() if self.connection() is not None else ""

    def _problem(self):
        conn = self.connection()
        if conn is None:
            path = self.site_name()
            if not path:
                return ""
            if self.mode == OPEN and not os.path.isfile(path):
                return self.tr("No such file: {}").format(path)
            if self.mode != OPEN and os.path.exists(path):
                return self.tr("The file exists already; choose another name.")
            return None
        if self.mode == OPEN:
            return None if self.sites.currentItem() is not None else ""
        key = self.key.text().strip()
        if not SITE_KEY.match(key):
            return self.tr("The site key takes letters, digits, _ and - (at most 40).") \
                if key else ""
        taken = {self.sites.item(k).data(Qt.UserRole) for k in range(self.sites.count())}
        if key.lower() in {t.lower() for t in taken}:
            return self.tr("The database holds a site '{}' already; choose another "
                           "key.").format(key)
        return None

    def _check(self):
        problem = self._problem()
        self.buttons.button(QDialogButtonBox.Ok).setEnabled(problem is None)
        if problem:
            self._say(problem, error=True)
        else:
            self._say(*self._note)

    def _accept_if_ready(self):
        if self._problem() is None:
            self.accept()


class SitePropertiesDialog(QDialog):
    """The open site: its name, where it is kept, whether this role may
    change it, and, for a site in a database, its photo root and this
    computer's folder of the shared photos (a setting per site)."""

    def __init__(self, store, parent=None):
        super().__init__(parent)
        self.store = store
        self.setWindowTitle(self.tr("Site properties"))
        self.setMinimumWidth(600)
        info = store.info()
        form = QFormLayout(self)
        shared = is_postgres_name(store.path)
        form.addRow(self.tr("Site name:"), QLabel(info.get("name", "")))
        where = QLabel(where_stored(self.tr, store.path) if shared else store.path)
        where.setTextFormat(Qt.PlainText)
        where.setWordWrap(True)
        where.setTextInteractionFlags(Qt.TextSelectableByMouse)
        form.addRow(self.tr("Database:") if shared else self.tr("File:"), where)
        form.addRow(self.tr("CRS:"), QLabel(info.get("crs") or self.tr("local (face view)")))
        form.addRow(self.tr("Access:"), QLabel(
            self.tr("read-only: this database role may read the site but not change it")
            if store.read_only and shared else
            self.tr("read-only: the file cannot be written") if store.read_only else
            self.tr("read and write")))
        self.local = QgsFileWidget()
        self.local.setStorageMode(QgsFileWidget.GetDirectory)
        if shared:
            root = QLabel(info.get("photo_root") or self.tr("(none: photo paths are absolute)"))
            root.setTextFormat(Qt.PlainText)
            root.setWordWrap(True)
            root.setTextInteractionFlags(Qt.TextSelectableByMouse)
            form.addRow(self.tr("Photo root of the site:"), root)
            self.local.setFilePath(photo_roots.local_photo_root(store.path))
            form.addRow(self.tr("Photo folder on this computer:"), self.local)
            note = QLabel(self.tr("Where this computer sees the site's shared photo folder "
                                  "(another drive letter or mount point). Empty: the site's "
                                  "photo root. Kept in your QGIS settings, for this site only."))
            note.setWordWrap(True)
            note.setMinimumWidth(440)
            form.addRow(note)
        else:
            form.addRow(self.tr("Photo folder:"), QLabel(self.tr("photo paths are relative "
                                                              "to the site file's folder")))
        buttons = QDialogButtonBox(QDialogButtonBox.Ok | QDialogButtonBox.Cancel)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)

    def local_folder(self):
        return self.local.filePath().strip()
