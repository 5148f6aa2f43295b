"""Driving the running paraview GUI as a user does, from its Python (`paraview --script`):
ParaView's Python has no Qt bindings, so PyQt5 (Debian's python3-pyqt5, built against the
same Qt 5 libraries) reaches the application's widgets through QApplication.instance().
Used by TestPanelInGUI.py and scripts/figures/result_screenshots.py."""
import time


def application():
    """The GUI's QApplication (ImportError without PyQt5)."""
    from PyQt5.QtWidgets import QApplication

    return QApplication.instance()


def settle(app, seconds=0.5):
    """Let the GUI handle its events (panels, decorators and views update on them)."""
    end = time.time() + seconds
    while time.time() < end:
        app.processEvents()


def create_from_menu(app, simple, source, label="Elastic Quad Smoother", category="Quad Mesh",
                     apply=True):
    """Create a filter on `source` as a user does: its entry in the Filters menu, then (if
    `apply`) the Properties panel's Apply button (a filter created from Python counts as
    applied: its Apply button stays off and ParaView does not show it as it shows a new
    filter). Returns (filter or None, what went wrong or "")."""
    from PyQt5.QtWidgets import QMenu

    simple.SetActiveSource(source)
    settle(app)
    menus = [m for m in app.allWidgets() if isinstance(m, QMenu) and m.objectName() == "menuFilters"]
    actions = [a for m in menus for sub in m.findChildren(QMenu) if sub.title() == category
               for a in sub.actions() if a.text().replace("&", "") == label]
    if not actions:
        return None, "no Filters > %s > %s" % (category, label)
    actions[0].trigger()
    settle(app)
    created = simple.GetActiveSource()
    if created is None or created is source:
        return None, "the menu entry created nothing"
    return created, press_apply(app) if apply else ""


def press_apply(app):
    """Press the Properties panel's Apply button; what went wrong, or ""."""
    from PyQt5.QtWidgets import QPushButton

    buttons = [b for b in app.allWidgets()
               if isinstance(b, QPushButton) and b.objectName() == "Accept" and b.isVisible()]
    if not buttons or not buttons[0].isEnabled():
        return "Apply is not up for the new filter"
    buttons[0].click()
    settle(app, 2.0)
    return ""
