"""The ParaView plugin's proxies (Plugins/ParaView/AnimSeg/AnimSeg.xml) agree with the classes they
drive: every enumeration entry is the value the class's SetXToY() helper sets, every property's
default is the class's own, every command exists. Needs no ParaView: the XML is read as XML."""

import re
import xml.etree.ElementTree as ElementTree

import animseg
import pytest


def _proxies(source_dir):
    root = ElementTree.parse(source_dir / "Plugins" / "ParaView" / "AnimSeg" / "AnimSeg.xml")
    return [(proxy.get("name"), proxy.get("class"), proxy)
            for proxy in root.iter("SourceProxy")]


def _settable(proxy):
    """The int and double properties that set a value (not information-only)."""
    for kind in ("IntVectorProperty", "DoubleVectorProperty"):
        for prop in proxy.iter(kind):
            if prop.get("information_only") != "1" and prop.get("command", "").startswith("Set"):
                yield prop


def _camel(text):
    """'Rotation angle' -> 'RotationAngle', 'TopDown' -> 'TopDown'."""
    return "".join(word[:1].upper() + word[1:] for word in re.split(r"[^A-Za-z0-9]+", text))


def test_the_xml_names_wrapped_classes(source_dir):
    proxies = _proxies(source_dir)
    assert len(proxies) >= 10
    for name, cls, _ in proxies:
        assert hasattr(animseg, cls), f"{name}: no class {cls}"


def test_enumeration_values_are_the_class_constants(source_dir):
    checked = 0
    for name, cls, proxy in _proxies(source_dir):
        for prop in _settable(proxy):
            domain = prop.find("EnumerationDomain")
            if domain is None:
                continue
            setting = prop.get("command")[3:]
            instance = getattr(animseg, cls)()
            for entry in domain.iter("Entry"):
                helper = f"Set{setting}To{_camel(entry.get('text'))}"
                assert hasattr(instance, helper), f"{name}.{setting}: {cls} has no {helper}()"
                getattr(instance, helper)()
                value = getattr(instance, f"Get{setting}")()
                assert value == int(entry.get("value")), \
                    f"{name}.{setting} '{entry.get('text')}': the XML says {entry.get('value')}, " \
                    f"{cls}.{helper}() sets {value}"
                checked += 1
    assert checked >= 15


def test_defaults_and_commands_are_the_classes(source_dir):
    for name, cls, proxy in _proxies(source_dir):
        instance = getattr(animseg, cls)()
        for prop in _settable(proxy):
            setting = prop.get("command")[3:]
            assert hasattr(instance, "Set" + setting), f"{name}: {cls} has no Set{setting}"
            default = prop.get("default_values")
            if default is None or prop.get("number_of_elements") != "1":
                continue
            actual = getattr(instance, "Get" + setting)()
            assert float(actual) == pytest.approx(float(default)), \
                f"{name}.{setting}: the XML's default is {default}, {cls}'s is {actual}"
