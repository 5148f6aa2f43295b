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
LABELS = ["Size Array", "Fixed Points Array", "Boundary Sliding", "Feature Angle", "Method",
          "Sweep Mode", "Relaxation Factor", "Diagonal Weight", "Side Stiffening Rate",
          "Side Stiffening Onset", "Diagonal Rescaling", "Diagonal Jacobian", "Max Sweeps",
          "Convergence Tolerance", "Quality Patience", "Oscillation Damping", "Distortion Bound",
          "Max Newton Iterations", "Newton Residual Tolerance", "Newton Step Tolerance",
          "Number Of Threads"]
# The filter's description in parts (ParaView's XSL keeps no markup: each part starts with
# its name), none of them a wall of text.
PARTS = ["INPUT:", "OUTPUT:", "MAIN SETTINGS:"]
LONGEST_PART_WORDS = 160

db = sqlite3.connect(qch_path)
namespaces = [row[0] for row in db.execute("SELECT Name FROM NamespaceTable")]
checks.check("help namespace", namespaces == ["ElasticQuadSmoothing.org"], namespaces)
rows = list(db.execute("SELECT d.Data FROM FileNameTable n JOIN FileDataTable d "
                       "ON n.FileId = d.Id WHERE n.Name = ?", (PAGE,)))
if checks.check("the help holds %s" % PAGE, len(rows) == 1, "%d pages of that name" % len(rows)):
    # Qt's qCompress: a 4-byte big-endian length, then zlib.
    raw = zlib.decompress(bytes(rows[0][0])[4:])
    # The generated page names no charset, and the GUI's help browser reads it as Latin-1:
    # a character outside ASCII in the XML's Documentation would show as mojibake.
    checks.check("the page is plain ASCII", all(b < 128 for b in raw),
                 [raw[i - 20:i + 4] for i, b in enumerate(raw) if b >= 128][:3])
    page = raw.decode("utf-8")
    checks.check("the page is the filter's", "<title>Elastic Quad Smoother</title>" in page,
                 page[:200])
    missing = [label for label in LABELS if ">%s<" % label not in page]
    checks.check("the page documents every property", not missing, "missing: %s" % missing)
    stale = [w for w in ("README", ".md", "Global Newton", "placeholder") if w in page]
    checks.check("the page sends nobody elsewhere", not stale, stale)

    description = page.split('<div class="description">', 1)[-1].split("</div>", 1)[0]
    positions = [description.find(part) for part in PARTS]
    checks.check("the description has its parts in order: %s" % ", ".join(PARTS),
                 -1 not in positions and positions == sorted(positions), positions)
    if -1 not in positions:
        cuts = [0] + positions + [len(description)]
        words = [len(description[a:b].split()) for a, b in zip(cuts, cuts[1:])]
        checks.check("no part of the description is over %d words" % LONGEST_PART_WORDS,
                     max(words) <= LONGEST_PART_WORDS, words)
    # Size Array and Fixed Points Array are optional: no restriction may say an array is
    # required. ParaView prints each InputArrayDomain as "must contain a field array",
    # whatever its optional attribute says: one domain serves both choosers, so once.
    checks.check("no restriction says an array of scalars is required",
                 "An array of scalars is required" not in page)
    checks.check("the input's array restriction is printed once",
                 page.count("must contain a field array") == 1,
                 page.count("must contain a field array"))

with open(qch_path, "rb") as f:
    encoded = base64.b64encode(f.read()).decode("ascii")
with open(plugin_path, "rb") as f:
    plugin = f.read()
# ProcessXML writes the file as base64 string literals; the first 76 characters are one run.
checks.check("the plugin embeds the help file", encoded[:76].encode("ascii") in plugin,
             "the start of the .qch's base64 is not in %s" % plugin_path)

sys.exit(checks.summary())
