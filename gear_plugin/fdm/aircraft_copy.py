"""The generated aircraft copy: the user's JSBSim XML is never edited, the plugin edits a copy.

The aircraft folder (ours under ``aircraft/``, a JSBSim shipped one, or ``aircraft.path``) is mirrored
in a private temporary directory (its main XML copied, every other entry a symbolic link to the
original, read only), and the main XML is changed there with lxml:

* mass scaling: empty weight and point masses are scaled so that with the fuel as loaded the total
  is m_target; the inertia tensor is multiplied by m_target / m_xml (same geometry and distribution);
* <input> / <output> elements removed (no sockets, no JSBSim log files);
* any further edits asked for by the caller (for example ``<external_reactions>`` forces that the
  detailed gear applies) through :meth:`AircraftCopy.edit`; :func:`gate_strut` is the one that
  replaces a contact's linear spring and damper by a strut model's static curve used for the ground
  trim only.
"""
from __future__ import annotations

import math
import os
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import jsbsim
from lxml import etree

from gear_plugin import units
from gear_plugin.files import remove_orphans
from gear_plugin.paths import data_dir

_WEIGHT_UNIT_KG = {"LBS": units.LB, "KG": 1.0}
_LENGTH_UNIT_M = {"IN": units.INCH, "FT": units.FT, "M": 1.0}


class AircraftError(ValueError):
    """The aircraft named in a scenario cannot be found or used."""


def locate_aircraft(model: str) -> Path:
    """Folder of aircraft ``model``: ours (aircraft/) first, then JSBSim's shipped aircraft."""
    roots = [data_dir("aircraft"), Path(jsbsim.get_default_root_dir()) / "aircraft"]
    for root in roots:
        folder = root / model
        if (folder / f"{model}.xml").is_file():
            return folder
    ours = sorted(p.name for p in data_dir("aircraft").iterdir() if (p / f"{p.name}.xml").is_file())
    raise AircraftError(
        f"aircraft '{model}': no file {model}/{model}.xml under {roots[0]} or {roots[1]}; "
        f"ours: {', '.join(ours)} (or any JSBSim shipped aircraft name, or aircraft.path)"
    )


@dataclass(frozen=True)
class AircraftSource:
    """Where an aircraft comes from: ``name`` (its XML file stem, the JSBSim model name), the
    ``folder`` holding ``name.xml``, and the JSBSim root folders ``engine/`` and ``systems/`` beside
    it when the folder sits in a JSBSim root layout ``ROOT/aircraft/<folder>`` (None otherwise).
    The folder's own ``Engines/`` and ``Systems/`` JSBSim searches by itself (they travel with the copy)."""

    name: str
    folder: Path
    engine_dir: Path | None = None
    systems_dir: Path | None = None

    @property
    def xml(self) -> Path:
        return self.folder / f"{self.name}.xml"


def resolve_aircraft(model: str, path: str | None = None) -> AircraftSource:
    """The aircraft of a scenario: ``path`` (an aircraft folder or its main XML file, anywhere) when
    given, else the name ``model`` (ours, then JSBSim's shipped aircraft)."""
    if path is None:
        folder = locate_aircraft(model)
        return AircraftSource(model, folder, *_root_dirs(folder))
    given = Path(path).expanduser()
    if given.is_file():
        if given.suffix.lower() != ".xml":
            raise AircraftError(f"aircraft.path '{path}': not an .xml file; allowed: an aircraft folder or its main XML file")
        folder, name = given.parent.resolve(), given.stem
    elif given.is_dir():
        folder = given.resolve()
        name = folder.name if (folder / f"{folder.name}.xml").is_file() else _single_fdm_config(folder, path)
    else:
        raise AircraftError(f"aircraft.path '{path}': no such file or folder; allowed: an aircraft folder or its main XML file")
    return AircraftSource(name, folder, *_root_dirs(folder))


def _single_fdm_config(folder: Path, path: str) -> str:
    """Stem of the one ``<fdm_config>`` XML file of ``folder`` (an aircraft folder not named after its XML)."""
    configs = [p for p in sorted(folder.glob("*.xml")) if _root_tag(p) == "fdm_config"]
    if len(configs) != 1:
        found = ", ".join(p.name for p in configs) or "none"
        raise AircraftError(f"aircraft.path '{path}': expected {folder.name}.xml or exactly one <fdm_config> XML file "
                            f"in the folder (found: {found}); allowed: a folder with one aircraft, or the XML file itself")
    return configs[0].stem


def _root_tag(xml: Path) -> str | None:
    try:
        for _, elem in etree.iterparse(str(xml), events=("start",), resolve_entities=False, no_network=True):
            return elem.tag
    except etree.XMLSyntaxError:
        return None
    return None


def _root_dirs(folder: Path) -> tuple[Path | None, Path | None]:
    """``ROOT/engine`` and ``ROOT/systems`` when ``folder`` is ``ROOT/aircraft/<name>`` (JSBSim's layout)."""
    root = folder.parent.parent if folder.parent.name == "aircraft" else None
    if root is None or root == Path(jsbsim.get_default_root_dir()).resolve():
        return None, None    # JSBSim's own engine/ and systems/ are always on the search path
    found = [root / sub if (root / sub).is_dir() else None for sub in ("engine", "systems")]
    return found[0], found[1]


def parse_aircraft_xml(xml: Path) -> etree._ElementTree:
    """Parse an aircraft XML safely (internal entities expanded, external ones never loaded, no network);
    a syntax error is one line."""
    parser = etree.XMLParser(remove_blank_text=False, resolve_entities="internal", no_network=True)
    try:
        return etree.parse(str(xml), parser)
    except etree.XMLSyntaxError as exc:
        raise AircraftError(f"{xml}: not valid XML ({exc})") from None
    except OSError as exc:
        raise AircraftError(f"{xml}: cannot be read ({exc})") from None


@dataclass
class AircraftCopy:
    """A private, editable copy of an aircraft folder: its XML parsed at once, its folder (the edited XML
    and links to the rest) made on first use of :attr:`root` (a reused loaded aircraft needs none).
    Remove it with :meth:`cleanup`."""

    model: str
    source: Path
    tree: etree._ElementTree = field(init=False)
    _root: Path | None = field(init=False, default=None)

    def __post_init__(self) -> None:
        self.tree = parse_aircraft_xml(self.source / f"{self.model}.xml")   # errors name the user's file

    @property
    def root(self) -> Path:
        """The copy's folder (made on first use)."""
        if self._root is None:
            remove_orphans(Path(tempfile.gettempdir()) / "gear_plugin-*-*", lambda p: p.name.split("-")[1])  # of killed runs
            self._root = Path(tempfile.mkdtemp(prefix=f"gear_plugin-{os.getpid()}-"))  # '-': not in mkdtemp's random part
            try:
                folder = self.aircraft_dir / self.model
                folder.mkdir(parents=True)
                for entry in self.source.iterdir():   # links, not copies: any folder size, never itself
                    if entry.name != f"{self.model}.xml":   # to the entry itself: a broken or looping link stays one
                        (folder / entry.name).symlink_to(entry.absolute(), target_is_directory=entry.is_dir())
            except BaseException:
                self.cleanup()
                raise
        return self._root

    @property
    def aircraft_dir(self) -> Path:
        return self.root / "aircraft"

    @property
    def xml_path(self) -> Path:
        return self.aircraft_dir / self.model / f"{self.model}.xml"

    def edit(self, change: Callable[[etree._Element], None]) -> None:
        change(self.tree.getroot())

    def scale_mass(self, mass_kg: float) -> float:
        """Scale empty weight and point masses (fuel stays as loaded) so the total is ``mass_kg``, and the
        inertia tensor by m_target / m_xml; returns the structural mass factor k."""
        root = self.tree.getroot()
        mb = root.find("mass_balance")
        structure = [mb.find("emptywt")] + [pm.find("weight") for pm in mb.findall("pointmass")]
        structure = [e for e in structure if e is not None]
        fuel_kg = total_mass_kg(root) - _kg(structure)
        if mass_kg <= fuel_kg:
            raise AircraftError(
                f"aircraft '{self.model}': aircraft.mass_kg = {mass_kg} is not above its fuel load {fuel_kg:.0f} kg"
            )
        k_inertia = mass_kg / total_mass_kg(root)
        k = (mass_kg - fuel_kg) / _kg(structure)
        for elem in structure:
            elem.text = repr(_value(elem) * k)
        for elem in (mb.find(tag) for tag in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")):
            if elem is not None:
                elem.text = repr(_value(elem) * k_inertia)
        return k

    def strip_io(self) -> None:
        """Remove <input> and <output> elements: a run opens no sockets and writes no JSBSim logs."""
        root = self.tree.getroot()
        for elem in root.findall("input") + root.findall("output"):
            root.remove(elem)

    def write(self) -> None:
        self.tree.write(str(self.xml_path), xml_declaration=True, encoding="utf-8")

    def cleanup(self) -> None:
        if self._root is not None:
            shutil.rmtree(self._root, ignore_errors=True)


def unique_contact_names(root: etree._Element) -> list[str]:
    """Rename non-BOGEY contacts whose name a BOGEY also has (c310: BOGEY and STRUCTURE 'NOSE'), so a
    name identifies one wheeled unit: '<name>_<type><index>'. Returns one note per renamed contact."""
    contacts = root.findall("./ground_reactions/contact")
    wheeled = {c.get("name") for c in contacts if c.get("type", "BOGEY").upper() == "BOGEY"}
    notes = []
    for i, c in enumerate(contacts):
        kind = c.get("type", "BOGEY").upper()
        if kind != "BOGEY" and c.get("name") in wheeled:
            new = f"{c.get('name')}_{kind.lower()}{i}"
            notes.append(f"contact {i} ({kind}) renamed '{c.get('name')}' -> '{new}': a BOGEY has that name")
            c.set("name", new)
    return notes


STRUT_TAGS = ("spring_coeff", "damping_coeff", "damping_coeff_rebound")


def table_data(table_ft_lbf: list[tuple[float, float]]) -> str:
    """The ``<tableData>`` text of (penetration ft, load lbf) rows, each float in its shortest exact repr."""
    return "".join(f"\n{x!r} {f!r}" for x, f in table_ft_lbf) + "\n"


def gate_strut(root: etree._Element, index: int, table: str, gate: str) -> None:
    """Replace the spring and damper of contact ``index`` (0-based <contact> order, = gear/unit[index])
    by ``<strut_force>`` = −gate × table(compression-ft), lbf: JSBSim's FGLGear then uses that function
    instead of k·x + b·ẋ. ``table`` (:func:`table_data`) is the static load (lbf, ≥ 0) against the
    penetration (ft), ``gate`` a property declared here with value 1 (the ground trim finds the static
    equilibrium on the table); the caller sets it to 0 after the trim, when its own strut force takes over."""
    contact = root.findall("./ground_reactions/contact")[index]
    for tag in STRUT_TAGS:
        for elem in contact.findall(tag):
            contact.remove(elem)
    product = etree.SubElement(etree.SubElement(etree.SubElement(contact, "strut_force"), "function"), "product")
    etree.SubElement(product, "property").text = gate
    etree.SubElement(product, "value").text = "-1.0"
    data = etree.SubElement(product, "table")
    etree.SubElement(data, "independentVar").text = f"gear/unit[{index}]/compression-ft"
    etree.SubElement(data, "tableData").text = table
    reactions = root.find("ground_reactions")
    if not any(e.text == gate for e in reactions.findall("property")):
        declaration = etree.Element("property", value="1.0")
        declaration.text = gate
        reactions.insert(0, declaration)


def xml_length_m(elem: etree._Element, what: str, default_unit: str) -> float:
    """The length an aircraft XML element holds, m: in its ``unit`` attribute, else in ``default_unit``
    (the unit JSBSim converts to, FGXMLElement::FindElementValueAsNumberConvertTo, when none is given)."""
    unit = elem.get("unit", default_unit).upper()
    if unit not in _LENGTH_UNIT_M:
        raise AircraftError(f"{xml_location(elem)}: <{what} unit='{unit}'>: unit not supported; allowed: IN, FT, M")
    return xml_number(elem, what) * _LENGTH_UNIT_M[unit]


def location_m(elem: etree._Element) -> tuple[float, float, float]:
    """(x, y, z) of a JSBSim <location> element in metres (structural frame; default unit IN)."""
    unit = elem.get("unit", "IN").upper()
    if unit not in _LENGTH_UNIT_M:
        raise AircraftError(f"aircraft XML <location unit='{unit}'>: unit not supported; allowed: IN, FT, M")
    return tuple(xml_number(elem.find(a), f"{elem.tag}/{a}") * _LENGTH_UNIT_M[unit] for a in "xyz")


def total_mass_kg(root: etree._Element) -> float:
    """Empty weight + point masses + tank contents of an aircraft XML, kg."""
    return _kg(_mass_items(root))


def _kg(elems: list[etree._Element]) -> float:
    return sum(_value(e) * _WEIGHT_UNIT_KG[_unit(e, "LBS")] for e in elems)


def _mass_items(root: etree._Element) -> list[etree._Element]:
    mb = root.find("mass_balance")
    items = [mb.find("emptywt")] + [pm.find("weight") for pm in mb.findall("pointmass")]
    prop = root.find("propulsion")
    if prop is not None:
        items += [t.find("contents") for t in prop.findall("tank") if t.find("contents") is not None]
    return [e for e in items if e is not None]


def _value(elem: etree._Element) -> float:
    return xml_number(elem, elem.tag)


def xml_file(elem: etree._Element) -> str:
    """The aircraft XML file ``elem`` was read from (its name attribute when it was not read from a file):
    what error messages name, so that they name the aircraft used, however it was given."""
    return elem.getroottree().docinfo.URL or repr(elem.getroottree().getroot().get("name", "?"))


def xml_location(elem: etree._Element) -> str:
    """Where ``elem`` is: its file and line."""
    return f"{xml_file(elem)}, line {elem.sourceline}"


def xml_number(elem: etree._Element | None, what: str, default: float | None = None) -> float:
    """The finite number an aircraft XML element holds (``default`` when there is no element and one is
    given); AircraftError (one line: file, line, element, value) for a missing element or a text that is
    not a number."""
    if elem is None and default is not None:
        return default
    if elem is None:
        raise AircraftError(f"aircraft XML: <{what}> is missing; allowed: an element holding a number")
    try:
        value = float(elem.text)
    except (TypeError, ValueError):
        value = math.nan
    if not math.isfinite(value):
        raise AircraftError(f"{xml_location(elem)}: <{what}> = {elem.text!r}: not a finite number; allowed: a number")
    return value


def check_aircraft_xml(root: etree._Element, source: AircraftSource, file_roots: list[str] = ()) -> None:
    """Before JSBSim reads it: the aircraft has a wheeled contact, and every ``file=`` reference names
    a file inside the allowed folders (:func:`allowed_roots`); AircraftError (one line) otherwise."""
    if not any(c.get("type", "BOGEY").upper() == "BOGEY" for c in root.findall("./ground_reactions/contact")):
        raise AircraftError(f"{source.xml}: no <ground_reactions><contact type='BOGEY'> (no gear unit); "
                            "allowed: an aircraft with wheeled gear")
    roots = allowed_roots(source, file_roots)
    for elem in root.iter():
        ref = elem.get("file") if isinstance(elem.tag, str) else None
        if ref is None:
            continue
        target = Path(os.path.normpath(Path(source.folder, ref)))   # an absolute ref stays itself
        if not any(target == r or r in target.parents for r in roots):
            raise AircraftError(
                f"{xml_location(elem)}: <{elem.tag} file='{ref}'> names {target}, outside the aircraft's folders; "
                f"allowed: files under {', '.join(map(str, roots[:4]))} (more with aircraft.file_roots)")


def allowed_roots(source: AircraftSource, file_roots: list[str] = ()) -> list[Path]:
    """The folders an aircraft's ``file=`` references may reach: its own folder, the engine/ and systems/
    folders beside it, ours (systems/), JSBSim's root and the scenario's ``aircraft.file_roots``."""
    found = [source.folder, source.engine_dir, source.systems_dir, data_dir("systems"),
             Path(jsbsim.get_default_root_dir()), *map(Path, file_roots)]
    return [Path(os.path.normpath(p.absolute())) for p in found if p is not None]


def _unit(elem: etree._Element, default: str) -> str:
    unit = elem.get("unit", default).upper()
    if unit not in _WEIGHT_UNIT_KG:
        raise AircraftError(f"aircraft XML <{elem.tag} unit='{unit}'>: unit not supported; allowed: LBS, KG")
    return unit
