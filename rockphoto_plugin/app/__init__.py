"""The application layer shared by the command line, Processing and the
QGIS desktop: the site project and the typed jobs.  No Qt, no QGIS."""
