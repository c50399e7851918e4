"""The client report (issue 18): a QGIS print layout from a .qpt template,
exported to PDF (needs QGIS; the content it shows is gathered without it in
``rockphoto_plugin.app.report_content``)."""
