"""Headless FreeCAD: the one link normaliser (nurbs_wb.fc.links)."""
import pytest

import Part

from nurbs_wb.errors import InputError
from nurbs_wb.fc import links


@pytest.fixture
def objs(doc):
    a = doc.addObject("Part::Box", "A")
    b = doc.addObject("Part::Feature", "B")
    b.Shape = Part.makeLine((0, 0, 0), (1, 0, 0))
    doc.recompute()
    return a, b


def test_every_link_form_gives_the_same_entries(objs):
    a, b = objs
    assert links.link_entries(None) == []
    assert links.link_entries(a) == [(a, [])]
    assert links.link_entries((a, "Vertex1")) == [(a, ["Vertex1"])]
    assert links.link_entries((a, ("Vertex1", "", "Vertex2"))) == [(a, ["Vertex1", "Vertex2"])]
    assert links.link_entries([a, (b, ["Edge1"]), (None, "Edge1"), None]) == \
        [(a, []), (b, ["Edge1"])]
    assert links.link_entries([(a, ""), (a, ["Vertex3"])]) == [(a, []), (a, ["Vertex3"])]


def test_property_values(objs, doc):
    a, b = objs
    assert links.link_sub_list([a, (b, "Edge1")]) == [(a, ""), (b, ["Edge1"])]
    holder = doc.addObject("App::FeaturePython", "Holder")
    holder.addProperty("App::PropertyLinkSubList", "Links")
    holder.Links = links.link_sub_list([a, (b, "Edge1")])
    assert [o.Name for o, _ in holder.Links] == ["A", "B"]      # the whole object is kept
    assert links.link_sub((b, "Edge1")) == (b, ["Edge1"])
    assert links.link_sub(a) == (a, [])
    assert links.link_sub((None, "Edge1")) is None
    with pytest.raises(InputError, match="the comb links 2 objects"):
        links.link_sub([a, b], "comb")


def test_sub_elements_and_grouping(objs):
    a, b = objs
    scattered = [(a, "Edge1"), (b, "Edge1"), (a, ["Edge3", "Edge2"])]
    assert links.sub_element_links(scattered + [b]) == \
        [(a, "Edge1"), (b, "Edge1"), (a, "Edge3"), (a, "Edge2"), (b, "")]
    assert links.grouped_links(scattered) == [(a, ("Edge1", "Edge3", "Edge2")), (b, ("Edge1",))]


def test_is_link_tells_links_from_points(objs):
    a, b = objs
    assert links.is_link(a) and links.is_link((a, "Vertex1")) and links.is_link([a, (b, [])])
    assert not links.is_link([(0, 0, 0), (1, 2, 3)]) and not links.is_link([])
    assert not links.is_link((None, "Edge1")) and not links.is_link("points.csv")
