"""The PostgreSQL connections saved in QGIS (Browser › PostgreSQL) as places
for sites (issue 19).

A site in such a connection is named ``qgis-connection='NAME' site=KEY``
(:func:`app.site_names.qgis_connection_site`): the name holds no host, user
or password.  :func:`install` gives the app layer the two things only QGIS
knows: the libpq connection string of a saved connection, with the user and
password of its authentication configuration read from QGIS's auth manager
at connect time (:func:`connection_dsn`; kept in this process's memory only,
never in the project, the settings, the log or a message), and the
surveyor's local folder of a site's photos (:mod:`.photo_roots`).
"""
import threading

from qgis.core import (QgsApplication, QgsAuthMethodConfig, QgsDataSourceUri,
                       QgsProviderRegistry)

from rockphoto_plugin.app import postgis_store
from rockphoto_plugin.app.site_names import qgis_connection_of, quoted
from rockphoto_plugin.app.site_store import SiteError
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP

from . import photo_roots

#: connection name -> (the connection's URI, its libpq string): what a job's
#: thread uses (the auth manager is read in the UI thread that opened the site)
_resolved = {}
_lock = threading.Lock()


def saved_connections():
    """{name: QgsDataSourceUri} of the PostgreSQL connections saved in QGIS."""
    md = QgsProviderRegistry.instance().providerMetadata("postgres")
    if md is None:
        return {}
    return {name: QgsDataSourceUri(conn.uri()) for name, conn in sorted(md.connections().items())}


def _credentials(authcfg, connection):
    """(user, password) of an authentication configuration."""
    manager = QgsApplication.authManager()
    cfg = QgsAuthMethodConfig()
    ok = manager.loadAuthenticationConfig(authcfg, cfg, True)
    ok = ok[0] if isinstance(ok, tuple) else ok
    if not ok or not cfg.isValid(True):
        raise SiteError(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "the authentication configuration '{value}' of the QGIS "
                                "connection '{name}' cannot be read (is the master password "
                                "set?)"), value=authcfg, name=connection),
                        field="authcfg")
    return cfg.config("username"), cfg.config("password")


def connection_dsn(name):
    """The libpq connection string of the saved connection ``name`` (user
    and password from its authentication configuration)."""
    on_ui = threading.current_thread() is threading.main_thread()
    connections = saved_connections() if on_ui else None
    with _lock:
        cached = _resolved.get(name)
    if not on_ui and cached is not None:
        return cached[1]
    if connections is None:
        connections = saved_connections()
    uri = connections.get(name)
    if uri is None:
        raise SiteError(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "no PostgreSQL connection '{name}' is saved in QGIS (Browser › "
                                "PostgreSQL)"), name=name), field="qgis-connection")
    if cached is not None and cached[0] == uri.uri(False):
        return cached[1]
    user, password = uri.username(), uri.password()
    if uri.authConfigId():
        user, password = _credentials(uri.authConfigId(), name)
    words = [("service", uri.service()), ("host", uri.host()), ("port", uri.port()),
             ("dbname", uri.database()), ("user", user), ("password", password)]
    if uri.sslMode() != QgsDataSourceUri.SslPrefer:
        words.append(("sslmode", QgsDataSourceUri.encodeSslMode(uri.sslMode())))
    dsn = " ".join("%s=%s" % (k, quoted(v)) for k, v in words if v)
    with _lock:
        _resolved[name] = (uri.uri(False), dsn)
    return dsn


def forget_credentials():
    """Drop the credentials read so far (the plugin's unload)."""
    with _lock:
        _resolved.clear()


def install():
    """Let the app layer open sites in QGIS connections and find photos."""
    postgis_store.set_connection_resolver(connection_dsn)
    postgis_store.set_photo_root_resolver(photo_roots.local_photo_root)


def uninstall():
    postgis_store.set_connection_resolver(None)
    postgis_store.set_photo_root_resolver(None)
    forget_credentials()


def layer_uri(site_name, schema, table):
    """The postgres provider's URI of a monitoring layer of a site: a QGIS
    connection's own URI (its authcfg, not the password it gives), or the
    site name's host, database and user (the password from .pgpass or the
    service file, as for the site itself)."""
    connection = qgis_connection_of(site_name)
    if connection is not None:
        uri = saved_connections().get(connection)
        if uri is None:
            connection_dsn(connection)          # names the missing connection
    else:
        from psycopg2.extensions import parse_dsn
        dsn = postgis_store.parse_site_name(site_name)[0]
        words = parse_dsn(dsn)
        uri = QgsDataSourceUri(" ".join("%s=%s" % (k, quoted(v)) for k, v in words.items()
                                        if k != "password"))
    uri.setDataSource(schema, table, "geom", "", "fid")
    return uri.uri(False)
