"""The method registry: one record per method the workbench offers.

Kinds (the first part of each docs anchor): ``param`` (data parameterisations),
``mag`` (end-derivative magnitudes), ``knots`` (knot rules of interpolation and of least
squares), ``tangent`` (tangent estimators for point-only data), ``twist`` (corner twists
of constrained surfaces), ``spacing`` (data-point spacing on a curve), ``blend`` (the end
speeds of a blend curve), ``energy`` (fairness energies of smoothing and fairing).

A :class:`Method` holds the identifier (the same in the API, in object properties and in
the task panels), a short plain-words ``label`` (tooltips, combo boxes), the thesis
``equations``, what it ``needs``, its ``family`` (how the core calls it), the magnitude
method it is paired with in thesis Table 4.1 (``pairing``), where it is offered
(``scopes``), its ``domain`` test, its ``function`` and its docs ``anchor``
(``docs/methods.md#<kind>-<id lowercased>``).  Functions are named ``"module:name"``
and imported on first use, so the registry itself imports nothing heavy.

Everything else reads this table: the core's dispatch (:func:`get`), the feature
enumerations and tooltips (:func:`ids`, :func:`choices_words`), the task panels (through
the enumerations), the studies and the README's method list (checked by a test).

Adding a method = one record here + its function (+ its tests).  The function's
signature is the one of its ``family``:

* ``param``/``point``: ``f(points (N, 3) or a stack (B, N, 3), closed) -> params``;
  ``param``/``segment``: ``f(c, x, y, z) -> (a, b)`` per segment (chord length and the
  cosines of (3.12)), domain ``d(c, x, y, z)`` raising :class:`MethodDomainError` and
  ``defined(c, x, y, z)`` -> the mask of the segments inside that domain (the segments
  outside it take the fallback of docs/methods.md#decision-w-fallback unless strict);
  ``param``/``custom``: ``f(values, n_params) -> params``;
* ``mag``: ``f(inputs: MagnitudeInputs) -> (tau0, tau1)``;
* ``knots``/``interpolation``: ``f(params, degree, constrained) -> interior knots``;
  ``knots``/``least-squares``: ``f(params, n_poles, degree) -> flat knots``;
* ``tangent``: a :class:`~nurbs_wb.core.tangents.TangentRule`;
* ``twist``: ``f(inputs: TwistInputs) -> (twists (4, 3), lambda or None, warnings)``;
* ``spacing``: ``f(source, n, progress=None) -> (lengths, iterations, warnings)``, domain
  ``d(source)``; ``progress`` (:mod:`nurbs_wb.core.progress`) may cancel the iterative ones.
* ``blend``: ``f(inputs: BlendInputs) -> (tau0, tau1)``.
"""
import importlib
from dataclasses import dataclass, field

from nurbs_wb.errors import InputError

#: kind -> the noun used in messages
KINDS = {"param": "parameterisation", "mag": "derivative-magnitude method",
         "knots": "knot method", "tangent": "tangent method", "twist": "twist method",
         "spacing": "spacing method", "blend": "blend magnitude method",
         "energy": "fairness energy"}
#: where a method can be offered: interpolated curves, surfaces, least-squares curves,
#: curves resampled from an edge, blend curves
SCOPES = ("curve", "surface", "approx", "resample", "blend")
#: what a method may need, in plain words (``Method.needs``)
NEEDS = {
    "tangents": "a unit tangent at every data point (given, or estimated from the points)",
    "parameters": "the parameter values, one per data point",
    "end_magnitudes": "the two end magnitudes (or typed end-derivative vectors)",
    "end_derivative_basis": "the constrained system's responses to the end derivatives",
    "planar": "a planar curve",
    "convex": "a strictly convex curve (no inflection, no straight part)",
    "twists": "the four corner twist vectors",
}
DOCS = "docs/methods.md"


@dataclass(frozen=True)
class Method:
    """One method (see the module docstring)."""
    kind: str
    id: str
    label: str
    equations: str = ""
    needs: tuple = ()
    family: str = ""
    pairing: str = None
    scopes: tuple = SCOPES
    vectorised: bool = True
    impl: str = ""
    domain_impl: str = ""
    defined_impl: str = ""
    aliases: tuple = ()
    _cache: dict = field(default_factory=dict, compare=False, repr=False)

    @property
    def anchor(self):
        """``docs/methods.md#<kind>-<id lowercased>``."""
        return "%s#%s-%s" % (DOCS, self.kind, self.id.lower())

    @property
    def function(self):
        """The implementation (imported on first use); None for a method that is only an
        input (Custom)."""
        return self._resolve("function", self.impl)

    @property
    def domain(self):
        """The domain test (raises :class:`~nurbs_wb.errors.MethodDomainError`), or None
        when the method applies to any valid input."""
        return self._resolve("domain", self.domain_impl)

    @property
    def defined(self):
        """Segment methods with a domain test: ``defined(c, x, y, z)`` -> the mask of the
        segments where the method is defined; None when it has no domain test."""
        return self._resolve("defined", self.defined_impl)

    @property
    def needs_tangents(self):
        return "tangents" in self.needs

    @property
    def text(self):
        """The plain-words description users see (tooltips, combo items): the label; the
        equations are in the docs (:func:`choices_text` writes both)."""
        return self.label

    def _resolve(self, key, path):
        if not path:
            return None
        if key not in self._cache:
            module, name = path.split(":")
            self._cache[key] = getattr(importlib.import_module(module), name)
        return self._cache[key]


_P = "nurbs_wb.core.parameterisation:"
_M = "nurbs_wb.core.magnitudes:"
_K = "nurbs_wb.core.knots:"
_A = "nurbs_wb.core.approximate:"
_T = "nurbs_wb.core.tangents:"
_W = "nurbs_wb.core.twist:"
_S = "nurbs_wb.core.spacing:"
_B = "nurbs_wb.core.blend:"
_CURVES = ("curve", "surface")
_TANGENTS = ("tangents",)


def _param(ident, label, equations, impl, family="point", pairing="TCL", **kw):
    return Method("param", ident, label, equations, family=family, pairing=pairing,
                  impl=_P + impl if impl else "", **kw)


def _segment(ident, label, equations, impl, domain="", defined=""):
    return _param(ident, label, equations, impl, family="segment", pairing="Own",
                  needs=_TANGENTS, domain_impl=_P + domain if domain else "",
                  defined_impl=_P + defined if defined else "")


METHODS = (
    # -- parameterisations (thesis §2.2, Ch.3), in the order of Tables 4.1a/4.1b ------
    _param("ES", "equally spaced", "(2.18)", "es_params"),
    _param("CL", "chord length", "(2.19)", "cl_params"),
    _param("Cent", "centripetal (Lee)", "(2.20)", "centripetal_params"),
    _param("Geom", "geometric mean of ES, CL and Cent", "(2.21)", "geometric_mean_params"),
    _param("Harm", "harmonic mean of ES, CL and Cent", "(2.22)", "harmonic_mean_params"),
    _param("CA", "circular arc lengths", "(2.23)-(2.25)", "ca_params", pairing="TAL",
           vectorised=False),
    _param("FSimp", "Farin simple, a = b = 1.2c", "(2.29)", "fsimp_magnitudes",
           family="segment", pairing="FSimp", needs=_TANGENTS),
    _segment("W0", "Ball orthogonal W=0", "(3.13)-(3.14)", "w0_magnitudes"),
    _segment("W0RP", "W=0 relaxed planar", "(3.15)-(3.16)", "w0rp_magnitudes"),
    _segment("W0RC", "W=0 relaxed circular", "(3.17)-(3.18)", "w0rc_magnitudes"),
    _param("CO", "circle orthogonal (Cripps & Ball)", "(3.19)-(3.21)", "co_params",
           pairing="Own", vectorised=False, domain_impl=_P + "co_domain"),
    _segment("W1", "Ball orthogonal W=1, the thesis recommendation", "(3.22)-(3.24)",
             "w1_magnitudes", "w1_domain", "w1_defined"),
    _segment("W2a", "W=2a, only where the tangents turn less than 36.9 deg",
             "(3.25)-(3.28)", "w2a_magnitudes",
             "w2a_domain", "w2a_defined"),
    _segment("W2b", "W=2b = Farin sophisticated", "(2.33)-(2.34)", "w2b_magnitudes"),
    _segment("W2c", "W=2c", "(3.29)-(3.30)", "w2c_magnitudes"),
    _param("Custom", "your own parameter values", "", "custom_params", family="custom",
           pairing=None, needs=("parameters",), scopes=("curve", "surface", "approx"),
           vectorised=False),
    # -- end-derivative magnitudes (thesis §2.3, (3.4)-(3.5), (3.31)-(3.37)) -------------
    Method("mag", "TCL", "total chord length", "(2.36)", impl=_M + "tcl_magnitudes"),
    Method("mag", "TAL", "total arc length of CA", "(2.37)", impl=_M + "tal_magnitudes"),
    Method("mag", "FSimp", "Farin simple, 1.2c/Delta", "(2.38)-(2.39)",
           impl=_M + "fsimp_end_magnitudes"),
    Method("mag", "Own", "the parameterisation's own end values", "(3.4)-(3.5)",
           impl=_M + "own_magnitudes"),
    Method("mag", "FO", "force orthogonality at the ends (Ball), the thesis recommendation",
           "(3.31)-(3.37)", needs=("end_derivative_basis",), impl=_M + "fo_end_magnitudes"),
    Method("mag", "Custom", "your own end magnitudes", "", needs=("end_magnitudes",),
           scopes=("curve",), impl=_M + "custom_magnitudes"),
    # -- knots (thesis §2.6; Piegl & Tiller §9.2.1, §9.4.1) ------------------------------
    Method("knots", "natural", "data parameters as knots (de Boor), the thesis default",
           "(2.45)-(2.46)", family="interpolation", scopes=_CURVES,
           impl=_K + "natural_interior_knots"),
    Method("knots", "averaged", "means of p consecutive parameters (Piegl & Tiller 9.8)",
           "(2.44)", family="interpolation", scopes=_CURVES,
           impl=_K + "averaged_interior_knots"),
    Method("knots", "uniform", "equally spaced", "(2.43)", family="interpolation",
           scopes=_CURVES, impl=_K + "uniform_interior_knots"),
    Method("knots", "auto", "least-squares averaging (Piegl & Tiller 9.68), the resampled "
           "rule where that is ill-conditioned", "", family="least-squares",
           scopes=("approx",), impl=_A + "auto_knots"),
    Method("knots", "averaged-ls", "least-squares averaging (Piegl & Tiller 9.68-9.69)", "",
           family="least-squares", scopes=("approx",), impl=_A + "averaged_knots",
           aliases=("averaging",)),
    Method("knots", "resampled", "means of p resampled parameters (Piegl & Tiller 9.8)", "",
           family="least-squares", scopes=("approx",), impl=_A + "resampled_averaged_knots"),
    # -- tangent estimators for point-only data -----------------------------------------
    Method("tangent", "circle", "tangent of the circle through three consecutive points",
           scopes=("curve", "surface", "approx"), impl=_T + "CIRCLE"),
    Method("tangent", "bessel", "Bessel (chord-length parabola) tangents",
           scopes=("curve", "surface", "approx"), impl=_T + "BESSEL"),
    # -- corner twists (thesis §2.6, Ch.6) -----------------------------------------------
    Method("twist", "zero", "zero twist (Ferguson)", scopes=("surface",),
           impl=_W + "zero_method"),
    Method("twist", "adini", "Adini: twist of the corner Coons patch", "(2.49)-(2.51)",
           scopes=("surface",), impl=_W + "adini_method"),
    Method("twist", "bessel", "Bessel: bilinear extrapolation of the grid's patch twists",
           scopes=("surface",), impl=_W + "bessel_method"),
    Method("twist", "improved", "improved (thesis Ch.6): exact 4x4 influence system",
           "(6.1), (6.18)", scopes=("surface",), impl=_W + "improved_method"),
    Method("twist", "given", "your own corner twists (typed, or dragged in the 3D view)",
           needs=("twists",), scopes=("surface",), impl=_W + "given_method"),
    # -- spacing (thesis Ch.5) -----------------------------------------------------------
    Method("spacing", "distance", "equal arc-length steps", "(5.3)", scopes=("resample",),
           impl=_S + "distance_spacing"),
    Method("spacing", "angle", "equal steps of turning", "(5.4)", scopes=("resample",),
           impl=_S + "angle_spacing"),
    Method("spacing", "weighted", "1/3 distance + 2/3 angle", "(5.5)", scopes=("resample",),
           impl=_S + "weighted_spacing"),
    Method("spacing", "mia", "maximum inscribed area, strictly convex planar curves only",
           "(5.6)", needs=("planar", "convex"), scopes=("resample",),
           impl=_S + "mia_spacing", domain_impl=_S + "check_convex"),
    Method("spacing", "cpd", "constant projected distance, the thesis recommendation",
           "(5.7)-(5.9)", scopes=("resample",), impl=_S + "cpd_spacing"),
    Method("spacing", "icpd", "CPD reflected at inflections", "(5.7)-(5.9)",
           scopes=("resample",), impl=_S + "icpd_spacing"),
    # -- end speeds of blend curves (one segment; docs/methods.md#blend) -----------------
    Method("blend", "FO", "force orthogonality on the cubic blend (W=0 unclamped), the "
           "default", "(3.13)-(3.14), (3.31)", scopes=("blend",), impl=_B + "fo_blend_magnitudes"),
    Method("blend", "Own", "W=1 segment magnitudes of the chord", "(3.22)-(3.24)",
           scopes=("blend",), impl=_B + "own_blend_magnitudes"),
    Method("blend", "MinVariation", "least curvature variation, integral of (dk/ds)^2 ds "
           "(numerical)", scopes=("blend",), impl=_B + "min_variation_magnitudes"),
    Method("blend", "Custom", "your own end speeds", needs=("end_magnitudes",),
           scopes=("blend",), impl=_B + "custom_blend_magnitudes"),
    # -- fairness energies of smoothing and fairing (docs/methods.md#fair-energy) --------
    Method("energy", "curvature", "least bending: int |C''|^2 du, about int k^2 ds",
           scopes=("approx",), impl="nurbs_wb.core.fair_energy:parametric_energy"),
    Method("energy", "jerk", "even curvature: int |C'''|^2 du, about int (dk/ds)^2 ds",
           scopes=("approx",), impl="nurbs_wb.core.fair_energy:parametric_energy"),
)

_BY_KEY = {(m.kind, m.id): m for m in METHODS}
_ALIASES = {(m.kind, a): m for m in METHODS for a in m.aliases}


def records(kind, scope=None):
    """The methods of ``kind`` (offered in ``scope`` if given), in registry order."""
    if kind not in KINDS:
        raise KeyError("unknown method kind %r; kinds: %s" % (kind, ", ".join(KINDS)))
    return tuple(m for m in METHODS if m.kind == kind and (scope is None or scope in m.scopes))


def ids(kind, scope=None):
    """The identifiers of :func:`records`."""
    return tuple(m.id for m in records(kind, scope))


def get(kind, ident, scope=None):
    """The :class:`Method` ``ident`` of ``kind``; an old identifier (see ``aliases``) gives
    its new record with a deprecation warning.  Unknown (or not offered in ``scope``):
    :class:`InputError` listing the valid identifiers."""
    m = _BY_KEY.get((kind, ident))
    if m is None and (kind, ident) in _ALIASES:
        from nurbs_wb.deprecation import warn
        m = _ALIASES[(kind, ident)]
        warn("the %s %r is now called %r" % (KINDS[kind], ident, m.id))
    if m is None or (scope is not None and scope not in m.scopes):
        raise InputError("unknown %s %r; valid: %s"
                         % (KINDS[kind], ident, ", ".join(ids(kind, scope))))
    return m


def current_id(kind, ident):
    """``ident``, or its new identifier if it is an old one (no warning; for migrating
    saved documents)."""
    m = _ALIASES.get((kind, ident))
    return m.id if m is not None else ident


def renamed_ids(kind):
    """``{old identifier: new identifier}`` of the renamed methods of ``kind`` (the
    ``RENAMED_VALUES`` of a feature's enumeration of that kind)."""
    return {old: m.id for (k, old), m in _ALIASES.items() if k == kind}


def choices_text(kind, scope=None):
    """``"id = label (equations); ..."`` (the docs and the report)."""
    return "; ".join("%s = %s" % (m.id, "%s %s" % (m.label, m.equations) if m.equations
                                  else m.label) for m in records(kind, scope))


def choices_words(kind, scope=None):
    """``"id = label; ..."``: the choices in plain words, for tooltips (users see no
    equation numbers; those are in the docs)."""
    return "; ".join("%s = %s" % (m.id, m.text) for m in records(kind, scope))


def own_pairing():
    """``{parameterisation: magnitudes}`` for the point-only methods whose Own magnitudes
    are their thesis Table 4.1a pairing (TCL, TAL)."""
    return {m.id: m.pairing for m in records("param")
            if m.family == "point" and m.pairing in ("TCL", "TAL")}
