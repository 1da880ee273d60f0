"""Links to document objects and their sub-elements, in one form.

A *link* as a console user, a selection or a property gives it is a document object, an
``(obj, "Vertex1")`` or ``(obj, ["Vertex1", "Edge2"])`` pair, or a list of these.
:func:`link_entries` turns any of them into ``[(obj, [sub, ...])]`` (entries without an
object dropped, empty sub-element names removed, ``[]`` = the whole object); the other
functions give the forms the properties and readers take.
"""


def is_object(value):
    """True for a document object."""
    return hasattr(value, "TypeId")


def _is_pair(value):
    """``(obj, "Sub")`` or ``(obj, ["Sub", ...])`` (``obj`` may be None: a broken link)."""
    if not (isinstance(value, (list, tuple)) and len(value) == 2
            and (value[0] is None or is_object(value[0]))):
        return False
    subs = value[1]
    return isinstance(subs, str) or (isinstance(subs, (list, tuple))
                                     and all(isinstance(s, str) for s in subs))


def is_link(value):
    """True if ``value`` is a link: an object, an ``(obj, subs)`` pair or a non-empty list
    of these (and not, say, a list of points)."""
    if is_object(value) or (_is_pair(value) and value[0] is not None):
        return True
    return (isinstance(value, (list, tuple)) and len(value) > 0
            and all(is_object(v) or _is_pair(v) for v in value))


def link_entries(source):
    """``[(obj, [sub, ...])]`` of a link (see the module docstring); None gives ``[]``."""
    if source is None:
        return []
    if is_object(source) or _is_pair(source):
        source = [source]
    out = []
    for item in source:
        if item is None:
            continue
        if is_object(item):
            obj, subs = item, []
        else:
            obj, subs = item[0], (item[1] if len(item) > 1 else [])
        if obj is None:
            continue
        subs = [subs] if isinstance(subs, str) else list(subs or [])
        out.append((obj, [s for s in subs if s]))
    return out


def link_sub_list(source):
    """``App::PropertyLinkSubList`` value of a link: ``[(obj, [subs])]``, ``(obj, "")`` for a
    whole object (an empty list would drop the entry)."""
    return [(obj, subs if subs else "") for obj, subs in link_entries(source)]


def link_sub(source, what="object"):
    """``App::PropertyLinkSub`` value ``(obj, [subs])`` of a link to one object (None for
    no link); a link to several objects raises ``InputError`` naming ``what`` it is for."""
    entries = link_entries(source)
    if not entries:
        return None
    if len({id(obj) for obj, _ in entries}) > 1:
        from nurbs_wb.errors import InputError
        raise InputError("the %s links %d objects: link one object (and its sub-elements)"
                         % (what, len(entries)))
    return (entries[0][0], [s for _, subs in entries for s in subs])


def sub_element_links(source):
    """``[(obj, sub)]``: one entry per sub-element in order, ``(obj, "")`` for a whole object."""
    return [(obj, s) for obj, subs in link_entries(source) for s in (subs or [""])]


def grouped_links(source):
    """``[(obj, (subs...))]``: the sub-elements of each object together, objects in the order
    they first appear (the form a ``PropertyLinkSubList`` keeps for scattered picks)."""
    grouped = []
    for obj, subs in link_entries(source):
        for entry in grouped:
            if entry[0] is obj:
                entry[1].extend(subs)
                break
        else:
            grouped.append((obj, list(subs)))
    return [(obj, tuple(subs)) for obj, subs in grouped]
