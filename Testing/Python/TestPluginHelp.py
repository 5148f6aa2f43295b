"""The plugin's GUI help (XML_DOCUMENTATION): the compiled Qt help file holds the filter's
page, the page documents every property without sending the user elsewhere, and the plugin
embeds that help file (the GUI registers it on load; "?" in the Properties panel opens it).

usage: python3 TestPluginHelp.py HELP.qch PLUGIN.so
"""
import base64
import sqlite3
import sys
import zlib

import eqtest

checks = eqtest.Checks("TestPluginHelp")
qch_path, plugin_path = sys.argv[1], sys.argv[2]
PAGE = "filters.ElasticQuadSmoother.html"
LABELS = ["Size Array", "Fixed Points Array", "Method", "Sweep Mode", "Relaxation Factor",
          "Diagonal Weight", "Side Stiffness C", "Side Stiffness D", "Diagonal Rescaling",
          "Diagonal Jacobian", "Maximum Number Of Sweeps", "Convergence Tolerance",
          "Quality Patience", "Oscillation Damping", "Distortion Bound",
          "Maximum Newton Iterations", "Newton Residual Tolerance", "Newton Step Tolerance",
          "Number Of Threads"]

db = sqlite3.connect(qch_path)
namespaces = [row[0] for row in db.execute("SELECT Name FROM NamespaceTable")]
checks.check("help namespace", namespaces == ["ElasticQuadSmoothing.org"], namespaces)
rows = list(db.execute("SELECT d.Data FROM FileNameTable n JOIN FileDataTable d "
                       "ON n.FileId = d.Id WHERE n.Name = ?", (PAGE,)))
if checks.check("the help holds %s" % PAGE, len(rows) == 1, "%d pages of that name" % len(rows)):
    # Qt's qCompress: a 4-byte big-endian length, then zlib.
    page = zlib.decompress(bytes(rows[0][0])[4:]).decode("utf-8")
    checks.check("the page is the filter's", "<title>Elastic Quad Smoother</title>" in page,
                 page[:200])
    missing = [label for label in LABELS if ">%s<" % label not in page]
    checks.check("the page documents every property", not missing, "missing: %s" % missing)
    stale = [w for w in ("README", ".md", "Global Newton", "placeholder") if w in page]
    checks.check("the page sends nobody elsewhere", not stale, stale)

with open(qch_path, "rb") as f:
    encoded = base64.b64encode(f.read()).decode("ascii")
with open(plugin_path, "rb") as f:
    plugin = f.read()
# ProcessXML writes the file as base64 string literals; the first 76 characters are one run.
checks.check("the plugin embeds the help file", encoded[:76].encode("ascii") in plugin,
             "the start of the .qch's base64 is not in %s" % plugin_path)

sys.exit(checks.summary())
