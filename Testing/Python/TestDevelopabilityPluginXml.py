"""pvpython test of the plugin's GUI metadata: for each of the four proxies (loaded from the built
plugin by their pvpython names), the property groups cover every property exactly once, every
property's documentation names its default (and its range where it has one), the expert
properties are panel_visibility="advanced", and the XML defaults and ranges equal the C++ ivar
initializers and clamp ranges of the filter headers. Every property tooltip of every proxy in the
file (the writer's too) is short: at most 60 words, and at most two sentences before its "Default"
sentence; the long explanations belong in the proxy's help text.

usage: pvpython TestDevelopabilityPluginXml.py PLUGIN.so Developability.xml
"""
import os
import re
import sys
import xml.etree.ElementTree as ElementTree

from paraview.simple import LoadPlugin, Sphere, Delete

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


plugin_file, xml_file = sys.argv[1], sys.argv[2]
filters_dir = os.path.join(os.path.dirname(os.path.abspath(xml_file)), "..", "Filters")
LoadPlugin(plugin_file, remote=False, ns=globals())

# The expected layout of the properties panel: groups in order, and the advanced properties.
EXPECTED = {
    "DevelopabilityFlow": {
        "label": "Developability Flow", "header": "vtkDevelopabilityFlowFilter.h",
        "groups": [("Energy", ["EnergyType"]),
                   ("Optimization", ["Optimizer", "MaximumIterations", "GradientTolerance", "StepSize"]),
                   ("Refinement", ["SubdivisionLevels", "Remesh", "SmallAngleThreshold"]),
                   ("Constraints", ["FidelityWeight", "MaximumDisplacement", "FixedPointsArray"]),
                   ("Input/output", ["MergeCoincidentPoints", "SnapshotInterval"])],
        "advanced": {"GradientTolerance", "StepSize", "SmallAngleThreshold", "MergeCoincidentPoints",
                     "SnapshotInterval"},
    },
    "DevelopabilitySubdivide": {
        "label": "Developability Subdivide", "header": "vtkDevelopabilitySubdivideFilter.h",
        "groups": [("Subdivision", ["NumberOfSubdivisions"]), ("Input", ["MergeCoincidentPoints"])],
        "advanced": {"MergeCoincidentPoints"},
    },
    "DevelopabilitySeamCut": {
        "label": "Developability Seam Cut", "header": "vtkDevelopabilitySeamCutFilter.h",
        "groups": [("Cut", ["CutMode", "EnergyThreshold", "AngleDefectThreshold", "EnergyType"]),
                   ("Cut weights", ["LengthWeight", "RulingWeight"]),
                   ("Input", ["MergeCoincidentPoints"])],
        "advanced": {"EnergyType", "LengthWeight", "MergeCoincidentPoints"},
    },
    "DevelopabilityFlatten": {
        "label": "Developability Flatten", "header": "vtkDevelopabilityFlattenFilter.h",
        "groups": [("Flattening", ["BoundaryMode"]),
                   ("Pieces", ["ResolveOverlaps", "GlueCracks", "CrackTolerance", "DistortionTolerance", "MergePieces"]),
                   ("Layout", ["PieceMargin"])],
        "advanced": {"CrackTolerance", "BoundaryMode"},
    },
}
PROPERTY_TAGS = ("IntVectorProperty", "DoubleVectorProperty", "StringVectorProperty")


def number(text):
    return float(text.strip())


def documented_default(doc):
    """The token after the first 'Default' ('0.001', 'on', 'Covariance', 'empty'), or None."""
    match = re.search(r"Default:? (\S+?)[;.,:)]?(?:\s|$)", doc)
    return match.group(1) if match else None


# A property's documentation is its tooltip: at most this many words in all, and at most this many
# sentences before the "Default" sentence (the explanations go into the proxy's help text).
TOOLTIP_MAX_WORDS = 60
TOOLTIP_MAX_SENTENCES = 2
ABBREVIATIONS = {"eq", "eqs", "app", "fig", "figs", "sec", "e.g", "i.e", "cf", "vs"}


def sentence_ends(text):
    """The number of sentence-ending periods of text: a period before whitespace or the end, not
    the one of an abbreviation ('eq. 3', 'App. B.5', 'e.g.') nor one inside a number ('0.02')."""
    count = 0
    for match in re.finditer(r"\.(?=\s|$)", text):
        word = re.search(r"[\w.]*$", text[:match.start()]).group(0)
        if word.lower() not in ABBREVIATIONS:
            count += 1
    return count


def sentences_before_default(doc):
    """The number of sentences of doc (whitespace collapsed) before its "Default" sentence (all of
    doc when it names no default)."""
    default = re.search(r"\bDefault\b", doc)
    return sentence_ends(doc[:default.start()] if default else doc)


def header_facts(path):
    """ivar defaults, clamp ranges (from the source's checked setters) and boolean setters of a
    filter header."""
    with open(path) as stream:
        text = stream.read()
    # Enumeration values of the header and of the filters' common base (EnergyTypes).
    with open(os.path.join(os.path.dirname(path), "vtkDevelopabilityAlgorithm.h")) as stream:
        base = stream.read()
    enums = {name: int(value) for name, value in
             re.findall(r"^\s*([A-Z_]+) = (\d+),?", base + "\n" + text, re.M)}

    def value_of(token, kind):
        token = token.strip()
        if token in enums:
            return enums[token]
        if kind == "bool":
            return 1 if token == "true" else 0
        return float(token) if kind == "double" else int(token)

    defaults = {}
    for kind, name, _, value in re.findall(
            r"^\s*(double|int|bool|std::string) (\w+)( = ([^;]+))?;", text, re.M):
        defaults[name] = "" if kind == "std::string" else value_of(value, kind)
    # The checked setters of the numeric properties are defined in the filter's source:
    # vtkDevelopabilityCheckedSetterMacro(Class, Name, type, minimum, maximum).
    with open(path[:-2] + ".cxx") as stream:
        source = re.sub(r"\s+", " ", stream.read())
    clamps = {name: (value_of(lo.split("::")[-1], kind), value_of(hi.split("::")[-1], kind))
              for name, kind, lo, hi in re.findall(
                  r"vtkDevelopabilityCheckedSetterMacro\( ?\w+, (\w+), (int|double), ([^,]+), ([^)]+)\);",
                  source)}
    booleans = set(re.findall(r"vtkSetMacro\((\w+), bool\);", text))
    return defaults, clamps, booleans


root = ElementTree.parse(xml_file).getroot()
sphere = Sphere()
for proxy_name, expected in EXPECTED.items():
    xml = root.find(".//SourceProxy[@name='%s']" % proxy_name)
    check(xml is not None, "%s: no such proxy in the XML" % proxy_name)
    if xml is None:
        continue
    label = expected["label"]
    check(xml.get("label") == label, "%s: label %r" % (proxy_name, xml.get("label")))
    check(xml.find("./Hints/ShowInMenu[@category='Developability']") is not None,
          "%s: not in the Developability menu category" % proxy_name)
    pvpython_name = label.replace(" ", "")
    check(pvpython_name in globals(), "LoadPlugin did not define %s()" % pvpython_name)
    proxy = globals()[pvpython_name](Input=sphere)

    properties = [p for p in xml if p.tag in PROPERTY_TAGS and p.get("information_only") != "1"]
    names = [p.get("name") for p in properties]

    # 1. Groups: the expected labels in order, every property in exactly one group.
    groups = [(g.get("label"), [p.get("name") for p in g.findall("Property")])
              for g in xml.findall("PropertyGroup")]
    check(groups == expected["groups"], "%s: property groups %r" % (proxy_name, groups))
    grouped = [name for _, members in groups for name in members]
    check(sorted(grouped) == sorted(names),
          "%s: groups cover %r, properties are %r" % (proxy_name, sorted(grouped), sorted(names)))
    # ... and the server manager sees the same groups.
    sm = proxy.SMProxy
    sm_groups = []
    for g in range(sm.GetNumberOfPropertyGroups()):
        group = sm.GetPropertyGroup(g)
        sm_groups.append((group.GetXMLLabel(), [sm.GetPropertyName(group.GetProperty(k))
                                                for k in range(group.GetNumberOfProperties())]))
    check(sm_groups == expected["groups"], "%s: server-manager groups %r" % (proxy_name, sm_groups))

    # 2. Advanced properties, in the XML and as the panel sees them.
    advanced = {p.get("name") for p in properties if p.get("panel_visibility") == "advanced"}
    check(advanced == expected["advanced"], "%s: advanced properties %r" % (proxy_name, sorted(advanced)))
    for name in names:
        visibility = sm.GetProperty(name).GetPanelVisibility()
        want = "advanced" if name in expected["advanced"] else "default"
        check(visibility == want, "%s.%s: panel visibility %r, expected %r" % (proxy_name, name, visibility, want))

    # 3. Documentation names the default (and the range), which equal the C++ ones.
    defaults, clamps, booleans = header_facts(os.path.join(filters_dir, expected["header"]))
    cxx_properties = sorted(n for n in defaults if n[0].isupper())
    check(sorted(names) == cxx_properties,
          "%s: XML properties %r, C++ ivars %r" % (proxy_name, sorted(names), cxx_properties))
    for p in properties:
        name = p.get("name")
        doc = " ".join((p.findtext("Documentation") or "").split())
        default_text = p.get("default_values", "")
        token = documented_default(doc)
        check(token is not None, "%s.%s: the documentation does not name the default" % (proxy_name, name))
        check(p.get("command") == "Set" + name, "%s.%s: command %r" % (proxy_name, name, p.get("command")))
        entries = [(e.get("value"), e.get("text")) for e in p.findall("./EnumerationDomain/Entry")]
        rng = p.find("./IntRangeDomain")
        rng = rng if rng is not None else p.find("./DoubleRangeDomain")
        cxx_default = defaults.get(name)
        if entries:
            texts = dict(entries)
            check(token == texts.get(default_text),
                  "%s.%s: documented default %r, XML default %r" % (proxy_name, name, token, texts.get(default_text)))
            values = [int(v) for v, _ in entries]
            check(name in clamps and (values[0], values[-1]) == clamps[name] and values == list(range(values[0], values[-1] + 1)),
                  "%s.%s: entries %r against the clamp range %r" % (proxy_name, name, values, clamps.get(name)))
            check(int(default_text) == cxx_default, "%s.%s: XML default %s, C++ %r" % (proxy_name, name, default_text, cxx_default))
        elif p.find("./BooleanDomain") is not None:
            check(token == ("on" if default_text == "1" else "off"),
                  "%s.%s: documented default %r, XML default %s" % (proxy_name, name, token, default_text))
            check(name in booleans, "%s.%s: no bool setter in the header" % (proxy_name, name))
            check(int(default_text) == cxx_default, "%s.%s: XML default %s, C++ %r" % (proxy_name, name, default_text, cxx_default))
        elif rng is not None:
            try:
                documented = number(token)
            except (TypeError, ValueError):
                documented = None
            check(documented == number(default_text),
                  "%s.%s: documented default %r, XML default %s" % (proxy_name, name, token, default_text))
            match = re.search(r"range \[([^,\]]+), ([^\]]+)\]", doc)
            check(match is not None, "%s.%s: the documentation does not name the range" % (proxy_name, name))
            # The XML's minimum is the clamp's; a maximum (a slider) only over a short integer
            # range, else an entry field; the documentation names the clamp range.
            clamp = tuple(map(float, clamps[name])) if clamps.get(name) is not None else None
            check(clamp is not None and number(rng.get("min")) == clamp[0],
                  "%s.%s: XML min %s, C++ clamp %r" % (proxy_name, name, rng.get("min"), clamps.get(name)))
            slider = rng.tag == "IntRangeDomain" and clamp is not None and clamp[1] - clamp[0] <= 100
            if slider:
                check(rng.get("max") is not None and number(rng.get("max")) == clamp[1],
                      "%s.%s: XML max %s, C++ clamp %r" % (proxy_name, name, rng.get("max"), clamps.get(name)))
            else:
                check(rng.get("max") is None, "%s.%s: a slider over %r" % (proxy_name, name, clamp))
            if match and clamp is not None:
                check((number(match.group(1)), number(match.group(2))) == clamp,
                      "%s.%s: documented range %s, C++ clamp %r" % (proxy_name, name, match.group(0), clamp))
            check(number(default_text) == cxx_default, "%s.%s: XML default %s, C++ %r" % (proxy_name, name, default_text, cxx_default))
        elif p.tag == "StringVectorProperty":
            check(default_text == cxx_default, "%s.%s: XML default %r, C++ %r" % (proxy_name, name, default_text, cxx_default))
            if default_text == "":
                check(token == "empty", "%s.%s: the documentation does not say the default is empty" % (proxy_name, name))
        else:
            check(False, "%s.%s: a property without a domain" % (proxy_name, name))
        # The proxy's own default (from the XML as ParaView parsed it).
        actual = proxy.GetPropertyValue(name)
        if hasattr(actual, "GetData"):
            actual = actual.GetData()
        if entries:
            actual = dict((t, v) for v, t in entries).get(actual, actual)
        check(str(actual) == default_text or (rng is not None and number(str(actual)) == number(default_text)),
              "%s.%s: proxy default %r, XML %r" % (proxy_name, name, actual, default_text))
    print("%s: %d properties in %d groups, %d advanced" % (proxy_name, len(names), len(groups), len(advanced)))
    Delete(proxy)

# 4. The flow's time information property, and its run counter.
flow_xml = root.find(".//SourceProxy[@name='DevelopabilityFlow']")
timesteps = flow_xml.find("./DoubleVectorProperty[@name='TimestepValues']")
check(timesteps is not None and timesteps.get("information_only") == "1"
      and timesteps.find("TimeStepsInformationHelper") is not None,
      "DevelopabilityFlow: no TimestepValues information property")
runs = flow_xml.find("./IntVectorProperty[@name='NumberOfFlowRuns']")
check(runs is not None and runs.get("information_only") == "1", "DevelopabilityFlow: no NumberOfFlowRuns information property")
Delete(sphere)

# 5. Every property tooltip of every proxy of the file (the Rulings filter's and the writer's too)
# is short: one sentence or two, then the Default sentence; the long explanations are paragraphs of
# the proxy's help text (its Documentation body).
for proxy_xml in root.iter():
    if proxy_xml.tag not in ("SourceProxy", "WriterProxy"):
        continue
    proxy_name = proxy_xml.get("name")
    for p in proxy_xml:
        if p.tag not in PROPERTY_TAGS:
            continue
        name = p.get("name")
        doc = " ".join((p.findtext("Documentation") or "").split())
        words = len(doc.split())
        check(words <= TOOLTIP_MAX_WORDS, "%s.%s: the documentation (the tooltip) has %d words, at most %d"
              % (proxy_name, name, words, TOOLTIP_MAX_WORDS))
        sentences = sentences_before_default(doc)
        check(sentences <= TOOLTIP_MAX_SENTENCES,
              "%s.%s: the documentation (the tooltip) has %d sentences before the Default sentence, at most %d"
              % (proxy_name, name, sentences, TOOLTIP_MAX_SENTENCES))

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("TestDevelopabilityPluginXml: all checks passed")
