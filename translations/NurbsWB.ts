<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1">
<context>
    <name>App::Property</name>
    <message>
        <source>Adini twists, for comparison</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adjacent edge the end is matched to (From = Edge)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adjacent edge the start is matched to (From = Edge)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Also read the construction lines/arcs of linked sketches</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Also read the construction lines/arcs of linked sketches (points always count)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Arc length of the blend</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Arc length of the inflection (-1 if none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Arc length of the spiral</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Automatic range centred on 0 (as far below 0 as above)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Automatic range: percentage of values ignored at each end (spikes at poles)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>B-spline/NURBS degree (ignored by the Bezier type)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bending energy of the curve: the squared curvature integrated over the length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bending energy of the faired curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bending energy of the original (inf for an original with corners, e.g. a polyline: its curvature is concentrated there)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bezier (degree = points - 1), BSpline (any degree) or NURBS (weights)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bezier type: control points of the part [0, t] (subdivision at t)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bezier type: control points of the part [t, 1] (subdivision at t)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bicubic: one bicubic Bezier patch per corner, one cubic per side; Multi-span: B-spline patches that keep the sides and meet the Faces G1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Black and white stripe pairs per 180°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV grid file (rows separated by blank lines, or row,col,x,y,z columns); used when Source is empty; relative to the document</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV/TXT/XYZ file of points (used when Source is empty)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV/TXT/XYZ points file (used when Source is empty); relative to the document</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Centre used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ClampedUniform (touches the end points), Uniform (unclamped) or Custom (Knots)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closed curves: the data point (1 = the first) at parameter 0 (Loft and Sweep start there); the shape does not depend on it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closed periodic curve through all points (C2 at the seam for cubics)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closed periodic curve, as smooth at the seam as elsewhere</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closed sections cut again near the previous one's start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closed sections: nearest = turn them the same way and cut each at its corner/point nearest the previous section's start; none = as given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour of each reference point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour of each vertex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour of the line joining the tooth tips</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour of the teeth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Column parameters for Parameterisation = Custom (one per column, increasing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Column parameters t_l on [0, 1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Columns of an embedded grid (0: a list of points)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Common corner of the N patches (when UseCentre)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connected sewn parts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Constrained (cross-boundary derivatives and corner twists); off = unconstrained, any degree</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Construction lines of a linked sketch that touch a data point set the tangent direction there</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Continuity with EndEdge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Continuity with StartEdge: G1 tangent, G2 curvature, G3 curvature derivative</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Control points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Control points (used when Source is empty)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corner labels of Twists: u0v0, u1v0, u0v1, u1v1 (u1 = last row, v1 = last column)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corner twist vectors: zero = zero twist (Ferguson); adini = Adini: twist of the corner Coons patch; bessel = Bessel: bilinear extrapolation of the grid's patch twists; improved = improved (thesis Ch.6): exact 4x4 influence system; given = your own corner twists (typed, or dragged in the 3D view)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corner twists S_uv used, in the order of TwistCorners (empty if unconstrained)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corner twists for Twist = given, in the order u0v0, u1v0, u0v1, u1v1 (set to the current twists when Twist becomes given; dragged in the 3D edit mode)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CountMode = tolerance: largest count tried</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CountMode = tolerance: max positional error (0 = not used)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CountMode = tolerance: max relative curvature error in % (0 = not used)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cross-boundary derivative magnitudes: the curve method applied to each row and column: TCL = total chord length; TAL = total arc length of CA; FSimp = Farin simple, 1.2c/Delta; Own = the parameterisation's own end values; FO = force orthogonality at the ends (Ball), the thesis recommendation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CrossCheckDeviation divided by the data's bounding-box diagonal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CrossCheckDeviation divided by the grid's bounding-box diagonal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crossing parameters of the u-curves along v (Custom; sorted order)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crossing parameters of the v-curves along u (Custom; sorted order)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crossing parameters: curves = the curves' own, averaged (nothing moved if they agree); or a parameterisation of the crossing points along each curve, averaged; Custom = CustomParametersU/V: ES = equally spaced; CL = chord length; Cent = centripetal (Lee); Geom = geometric mean of ES, CL and Cent; Harm = harmonic mean of ES, CL and Cent; CA = circular arc lengths; FSimp = Farin simple, a = b = 1.2c; W0 = Ball orthogonal W=0; W0RP = W=0 relaxed planar; W0RC = W=0 relaxed circular; CO = circle orthogonal (Cripps &amp; Ball); W1 = Ball orthogonal W=1, the thesis recommendation; W2a = W=2a, only where the tangents turn less than 36.9 deg; W2b = W=2b = Farin sophisticated; W2c = W=2c; Custom = your own parameter values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curvature variation of the curve: the squared rate of change of the curvature integrated over the length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curvature variation of the faired curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curvature variation of the original (inf for an original with corners)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curvature vectors at CurvaturePoints (a zero vector: straight there)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curve point at Parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CurveDeviation divided by the network's size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curves moved to the common crossing parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curves of one direction (profiles): sketches, wires or edges, any order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curves of the other direction (guides), each crossing every u-curve once</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data parameterisation (W1 recommended): ES = equally spaced; CL = chord length; Cent = centripetal (Lee); Geom = geometric mean of ES, CL and Cent; Harm = harmonic mean of ES, CL and Cent; CA = circular arc lengths; FSimp = Farin simple, a = b = 1.2c; W0 = Ball orthogonal W=0; W0RP = W=0 relaxed planar; W0RC = W=0 relaxed circular; CO = circle orthogonal (Cripps &amp; Ball); W1 = Ball orthogonal W=1, the thesis recommendation; W2a = W=2a, only where the tangents turn less than 36.9 deg; W2b = W=2b = Farin sophisticated; W2c = W=2c</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data parameterisation: ES = equally spaced; CL = chord length; Cent = centripetal (Lee); Geom = geometric mean of ES, CL and Cent; Harm = harmonic mean of ES, CL and Cent; CA = circular arc lengths; FSimp = Farin simple, a = b = 1.2c; W0 = Ball orthogonal W=0; W0RP = W=0 relaxed planar; W0RC = W=0 relaxed circular; CO = circle orthogonal (Cripps &amp; Ball); W1 = Ball orthogonal W=1, the thesis recommendation; W2a = W=2a, only where the tangents turn less than 36.9 deg; W2b = W=2b = Farin sophisticated; W2c = W=2c; Custom = your own parameter values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data parameters s_k on [0, 1] (closed: one more, for the return to the first point)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data point numbers (1 = the first) with a typed tangent, one per PointTangents entry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data points (used when Source and PointsFile are empty)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data points with an imposed tangent (drawn as handles)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree across the curves (lowered to the number of curves less one)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree across the rows (u, the row index)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree across the sections (lowered to what the number of sections allows)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree across the sections used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree along a row (v)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree of the B-spline (2-7)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree of the B-spline (3 = cubic, the recommended choice)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree of the Bézier (0: the lowest that holds both ends, G1+G1 -&gt; 3 ... G3+G3 -&gt; 7)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree of the blend built</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree of the curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree of the patches</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Derivative magnitudes at TangentPoints (empty or 0: chosen by the parameterisation)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Determinant of the system coupling the patches at the centre: 2 for an odd number of sides (always solvable), 0 for an even number (solved where the spokes allow it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Deviation: reference faces (signed distance along the normal), or vertices / a points object (distance of each point to the faces)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Direction of angle 0 (projected into the plane)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Direction of the light tubes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Direction towards the eye</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance of each data point to its curve point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance of each point to the curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Draw the colour bar beside the faces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edge the blend enters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edge the blend leaves (continuing it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edges or faces whose curvature is shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edges through data points: each sets the tangent where it passes through one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End angle (start + 360 for a full circle)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End curvature vector (G2; zero: a straight end)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End derivative magnitudes (FO recommended): TCL = total chord length; TAL = total arc length of CA; FSimp = Farin simple, 1.2c/Delta; Own = the parameterisation's own end values; FO = force orthogonality at the ends (Ball), the thesis recommendation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End derivative magnitudes of a constrained curve: TCL = total chord length; TAL = total arc length of CA; FSimp = Farin simple, 1.2c/Delta; Own = the parameterisation's own end values; FO = force orthogonality at the ends (Ball), the thesis recommendation; Custom = your own end magnitudes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End derivative magnitudes tau_0, tau_M (empty when unconstrained or closed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End derivatives across the sections (constrained interpolation); off = unconstrained</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End of an open curve: free / G0 = through the end point / G1 = and the tangent / G2 = and the curvature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End speeds: FO = force orthogonality on the cubic blend (W=0 unclamped), the default; Own = W=1 segment magnitudes of the chord; MinVariation = least curvature variation, integral of (dk/ds)^2 ds (numerical); Custom = your own end speeds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End tangent direction (G1, G2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End-derivative magnitudes across the sections (constrained interpolation): TCL = total chord length; TAL = total arc length of CA; FSimp = Farin simple, 1.2c/Delta; Own = the parameterisation's own end values; FO = force orthogonality at the ends (Ball), the thesis recommendation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Energy made least: curvature = least bending: int |C''|^2 du, about int k^2 ds; jerk = even curvature: int |C'''|^2 du, about int (dk/ds)^2 ds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Faces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Faces around the hole (optional, Multi-span): the fill is G1 to the face that owns or contains each edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Faces to analyse (FaceN, or whole objects: all their faces)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>False when OpenCASCADE could not interpolate the data (the deviations are then -1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>First factor of each patch's G1 condition at the centre: how the neighbouring spokes combine (their product is 1; docs/methods.md#fill-nsided-g1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flat knot vector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flat knot vector across the sections</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flat knot vector along the sections</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flat knot vector for the Custom knot style (points + degree + 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flat knot vector in u</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flat knot vector in v</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flat knot vector: poles + degree + 1 non-decreasing values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gap at the start and end joins, mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gap at the start and end joins, mm (-1: no adjacent edge)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gaussian / mean / largest absolute curvature, deviation from the Reference, or zebra stripes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grid points typed in, row by row (GridColumns points per row); used last</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grid rows: sketches, wires or edges (one per row, in order), or one Points object (structured, or with GridColumns)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Handle tips: point + tangent x magnitude x mean parameter interval / 3 (the edit mode's tangent handles)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How curves are moved to the common crossing parameters (shape kept): smooth = C1 quadratic map (degree doubles); linear = piecewise linear (C0: creases possible)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How the cross-check was made</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How the data parameters are chosen (Custom: Parameters): ES = equally spaced; CL = chord length; Cent = centripetal (Lee); Geom = geometric mean of ES, CL and Cent; Harm = harmonic mean of ES, CL and Cent; CA = circular arc lengths; FSimp = Farin simple, a = b = 1.2c; W0 = Ball orthogonal W=0; W0RP = W=0 relaxed planar; W0RC = W=0 relaxed circular; CO = circle orthogonal (Cripps &amp; Ball); W1 = Ball orthogonal W=1, the thesis recommendation; W2a = W=2a, only where the tangents turn less than 36.9 deg; W2b = W=2b = Farin sophisticated; W2c = W=2c; Custom = your own parameter values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How the source edge is evaluated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How well the spacing condition holds (CPD: spread of d+e)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Icon of the object in the tree</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Impose the end derivatives (tangent directions and magnitudes); off = unconstrained</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Improved twist: use the limit of λ for many spans instead of the value for this span count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Integral of (dkappa/ds)^2 ds over the blend</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Iso-curves per direction for faces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep the file's points in the document: it then reopens without the file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kept at the end: G0 = point, G1 = and tangent, G2 = and curvature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kept at the start: G0 = point, G1 = and tangent, G2 = and curvature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kind of conic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knot rule across the curves: natural = data parameters as knots (de Boor), the thesis default; averaged = means of p consecutive parameters (Piegl &amp; Tiller 9.8); uniform = equally spaced</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knot rule across the sections: natural = data parameters as knots (de Boor), the thesis default; averaged = means of p consecutive parameters (Piegl &amp; Tiller 9.8); uniform = equally spaced</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knot rule: auto = least-squares averaging (Piegl &amp; Tiller 9.68), the resampled rule where that is ill-conditioned; averaged-ls = least-squares averaging (Piegl &amp; Tiller 9.68-9.69); resampled = means of p resampled parameters (Piegl &amp; Tiller 9.8)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knot vector: natural = data parameters as knots (de Boor), the thesis default; averaged = means of p consecutive parameters (Piegl &amp; Tiller 9.8); uniform = equally spaced</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knot vectors: natural = data parameters as knots (de Boor), the thesis default; averaged = means of p consecutive parameters (Piegl &amp; Tiller 9.8); uniform = equally spaced</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knots inserted in every span of the original (more freedom, more poles); for an original with corners (a polyline), in every span of the tolerance fit it is faired on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest allowed deviation of the B-spline from the exact spiral</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest angle between the normals across shared edges (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest boundary deviation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest curvature found on the source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest distance allowed between a data point and the curve (true distance)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest distance allowed between the original curve and the faired one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest distance between crossing curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest distance from a data point to its curve point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest distance from the network curves to the surface: 60 points of each curve projected by OCC onto the surface's iso-curve at the curve's parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest distance from the sections to the surface: 60 points of each section projected by OCC onto the surface's iso-curve at the section's parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest distance of a data point to the curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest distance of the original (4000 points or more) to the faired curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest gap allowed between crossing curves (0 = 1e-7 of the network's size)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest gap on the internal edges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest jump of the normal curvature across shared edges (G2 check)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest normal angle of the initial (Coons) patches, before the G1 step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest normal angle on the internal edges (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest normal angle to EndFace along the last section (deg; -1 without a face)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest normal angle to StartFace along the first section (deg; -1 without a face)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest normal angle to each boundary face along its curve (deg, OCC, 41 points)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest normal angle to the neighbour faces (deg; -1 without neighbours)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest positional gap along shared edges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest value on the faces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest | |C(t) - centre| - radius | at 200 samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Line width in pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lower end of the colour range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lower end of the range shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make a solid (closed sections; planar end sections get caps)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max angle between the normals across each internal edge (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max cross-check deviation on each span</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max distance between this curve and OpenCASCADE's interpolant through the same points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max distance from this surface to Part.BSplineSurface.interpolate on the same grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max normal-curvature difference across each internal edge (G2 check)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max positional error against the source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max positional gap along each internal (spoke) edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max relative curvature error against the source, %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measure C0/G1 along the shared patch edges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measured continuity at each join (OCC evaluation of both edges)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measured continuity at each join with an adjacent edge (OCC evaluation of both edges): G0 gap, tangent angle, curvature difference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measured deviation of the B-spline from the exact spiral</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Middle weight: 0 line, &lt; 1 ellipse, 1 parabola, &gt; 1 hyperbola</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Multi-span: distance within which a side that is not a polynomial B-spline is approximated, relative to the model size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Multi-span: largest normal angle to the neighbour faces the fit may leave (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS weights, one per control point (empty: all 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Newell .bpt file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes from the analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes from the fill</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of control points (&lt;= number of data points)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of control points of the B-spline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of data points used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of grid columns (v)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of grid rows (u)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of points for CountMode = fixed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of points of each construction polyline (level 0 first)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of samples of each combed curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Objects or sub-elements giving the data points, in order: a sketch (all vertices, or its VertexN/EdgeN), vertices or edges of any shape, a Points object, a Draft wire/B-spline, a wire</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Objects or sub-elements giving the data points, in order: a sketch, vertices or edges, a Points object, a Draft wire/B-spline, a wire</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One increasing parameter per point for the Custom parameterisation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One line per shared edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One parameter per data point for the Custom parameterisation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One positive weight per pole (empty: all 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One split parameter in (0, 1) per edge, along the edge's direction (empty: 0.5 each)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One-line fit summary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One-line summary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optional face along the first section: the surface leaves it tangentially</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optional face along the last section: the surface meets it tangentially</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optional faces (FaceN) along boundary curves (first/last u- or v-curve): the surface meets them tangentially (the curves crossing a boundary must leave its face tangentially too)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optional positive weight per data point (empty: all 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>P0, P1, P2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter of each data point on the curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter of each data point on the curve (its foot point; Custom starts from these)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter s_k of each point (Points) on the interpolated curve, on [0, 1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter t of the de Casteljau construction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameterisation of the pole columns across the sections, averaged; Custom = CustomParameters: ES = equally spaced; CL = chord length; Cent = centripetal (Lee); Geom = geometric mean of ES, CL and Cent; Harm = harmonic mean of ES, CL and Cent; CA = circular arc lengths; FSimp = Farin simple, a = b = 1.2c; W0 = Ball orthogonal W=0; W0RP = W=0 relaxed planar; W0RC = W=0 relaxed circular; CO = circle orthogonal (Cripps &amp; Ball); W1 = Ball orthogonal W=1, the thesis recommendation; W2a = W=2a, only where the tangents turn less than 36.9 deg; W2b = W=2b = Farin sophisticated; W2c = W=2c; Custom = your own parameter values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters for Parameterisation = Custom (one per point, increasing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters for Parameterisation = Custom (one per section, +1 when Closed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters of the sections (u)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass exactly through the first and last data point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patch edges collapsed to a point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patch edges shared by two patches</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per boundary edge: deviation of its cubic Bézier (0 = exact)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per boundary edge: max distance from the source edge to the fill (OCC)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per boundary edge: max normal angle between the fill and its neighbour face (OCC; -1 without a neighbour)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per boundary edge: the neighbour face used (empty: none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per-row and per-column parameterisation, averaged; W methods use tangents estimated from the grid; Custom = CustomParametersU/V: ES = equally spaced; CL = chord length; Cent = centripetal (Lee); Geom = geometric mean of ES, CL and Cent; Harm = harmonic mean of ES, CL and Cent; CA = circular arc lengths; FSimp = Farin simple, a = b = 1.2c; W0 = Ball orthogonal W=0; W0RP = W=0 relaxed planar; W0RC = W=0 relaxed circular; CO = circle orthogonal (Cripps &amp; Ball); W1 = Ball orthogonal W=1, the thesis recommendation; W2a = W=2a, only where the tangents turn less than 36.9 deg; W2b = W=2b = Farin sophisticated; W2c = W=2c; Custom = your own parameter values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Periodic across the sections: the last section joins the first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plane normal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Points per row for RowMode Resample (0 = the largest vertex count, at least 4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Points per row of an unstructured Points object or of TypedGrid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Points typed in (used when Source and PointsFile are empty)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pole count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Poles across the sections</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Poles along the sections</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Poles in u</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Poles in v</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Poles of OCC's approximate at the same tolerance (-1: not run)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Poles of the faired curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Poles of the fitted curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Poles per patch (u x v, flattened: nu0, nv0, nu1, nv1, ...)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS of the distances</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Radius (&gt; 0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rainbow (blue to red) or Diverging (blue, white, red: for signed values)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range from the values (else from RangeMin to RangeMax)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference points (deviation)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refuse a W parameterisation that is undefined between some crossings; off (default): those segments use W0RP magnitudes, listed in FallbackSegments (docs/methods.md#decision-w-fallback)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refuse a W parameterisation that is undefined between some sections; off (default): those segments use W0RP magnitudes, listed in FallbackSegments (docs/methods.md#decision-w-fallback)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refuse a W parameterisation that is undefined on some row or column segment; off (default): those segments use W0RP magnitudes, listed in FallbackSegments (docs/methods.md#decision-w-fallback)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refuse a W parameterisation that is undefined on some segment; off (default): those segments use W0RP magnitudes, listed in FallbackSegments (docs/methods.md#decision-w-fallback)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refuse a W parameterisation where it is undefined; off (default): those segments use W0RP magnitudes, listed in FallbackSegments (docs/methods.md#decision-w-fallback)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Relative curvature difference at the joins</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Relative curvature difference at the joins (-1: none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Relative difference of dK/ds at the joins (-1: not measured below G3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row parameters for Parameterisation = Custom (one per row, increasing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row parameters s_k on [0, 1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row/column segments (counted from 1) where the parameterisation was undefined and W0RP magnitudes were used (empty: none; Strict refuses instead)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rows from sketches/wires: Resample = PointsPerRow points equally spaced by arc length; Vertices = the row's vertices (same count in every row)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run OCC's approximate at the same tolerance and degree (Auto: up to 2000 points; it is slow for many points)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Same-system mode: max pole difference / data size (round-off expected); else -1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample points on the source (all curves stacked)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples per edge (or per iso-curve)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples per edge for the continuity measurements</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Second factor of each patch's G1 condition at the centre (docs/methods.md#fill-nsided-g1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Section curves in order: sketches, wires (edges joined) or single edges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SectionDeviation divided by the sections' size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sections turned round to run like the previous one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Segments (counted from 1: segment k joins points k and k+1) where the W parameterisation was undefined and W0RP magnitudes were used (empty: none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Segments (counted from 1: segment k joins points k and k+1) where the parameterisation was undefined and W0RP magnitudes were used (empty: none; Strict refuses instead)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Segments across the sections (counted from 1) where the parameterisation was undefined and W0RP magnitudes were used (empty: none; Strict refuses instead)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sew the faces along shared edges into shells</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shape factor r &gt; -1 (0 = clothoid, curvature linear in arc length)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the construction at Parameter: de Casteljau (Bezier type) or de Boor (BSpline, NURBS); display only, the Shape is the curve alone</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the control polygon (display only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Signed curvature at the end</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Signed curvature at the start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Signed total winding angle theta(S)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sketch, vertices or Points object giving the control points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sketch, vertices, Points object or wire giving the data points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Smallest value on the faces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source edge (object + EdgeN), or an object with a single edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spacing method: distance = equal arc-length steps; angle = equal steps of turning; weighted = 1/3 distance + 2/3 angle; mia = maximum inscribed area, strictly convex planar curves only; cpd = constant projected distance, the thesis recommendation; icpd = CPD reflected at inflections</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Split parameters used (per edge; sigma = 1/(1+alpha))</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start curvature vector (G2): its direction is the principal normal, its length the curvature (zero: a straight end)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start of an open curve: free / G0 = through the end point / G1 = and the tangent / G2 = and the curvature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start parameters, then corrected to the foot points: ES = equally spaced; CL = chord length; Cent = centripetal (Lee); Geom = geometric mean of ES, CL and Cent; Harm = harmonic mean of ES, CL and Cent; CA = circular arc lengths; FSimp = Farin simple, a = b = 1.2c; W0 = Ball orthogonal W=0; W0RP = W=0 relaxed planar; W0RC = W=0 relaxed circular; CO = circle orthogonal (Cripps &amp; Ball); W1 = Ball orthogonal W=1, the thesis recommendation; W2a = W=2a, only where the tangents turn less than 36.9 deg; W2b = W=2b = Farin sophisticated; W2c = W=2c; Custom = your own parameter values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start tangent direction (G1, G2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Straight (degree 1) between sections</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stripe coordinate per vertex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Swap grid rows and columns (u and v)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tangent angle at the joins, degrees (atan2 of cross and dot)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tangent angle at the joins, degrees, by atan2 of cross and dot (-1: none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tangent directions at TangentPoints</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tangent estimate for point-only data (needed by the W/Farin methods and estimated end tangents): circle = tangent of the circle through three consecutive points; bessel = Bessel (chord-length parabola) tangents</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tangent estimate for the W methods and the cross-boundary directions: circle = tangent of the circle through three consecutive points; bessel = Bessel (chord-length parabola) tangents</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tangent estimate of the pole columns (W methods and end directions): circle = tangent of the circle through three consecutive points; bessel = Bessel (chord-length parabola) tangents</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TangentEdges set the curvature there too (G2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The B-spline edge to fair (object + EdgeN, an object with one edge, or a wire of several edges, joined)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The N boundary edges of the hole (a closed loop, any order)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The construction shown (not part of the Shape): its polylines' points, one after the other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The curve's end: Free (no derivative imposed), Tangent (G1: a tangent direction), Curvature (G2: tangent and curvature); Constrained off makes both ends free</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The curve's start: Free (no derivative imposed), Tangent (G1: a tangent direction), Curvature (G2: tangent and curvature); Constrained off makes both ends free</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The curves between whose crossings the parameterisation was undefined and W0RP magnitudes were used (empty: none; Strict refuses instead)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The data points used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The data points used (global)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The embedded copy of the file's points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The grid used, row by row</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The spaced data points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Those of TangentPoints that also get a curvature, one per PointCurvatures entry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time OCC took (-1: not run)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time stamp and size of the data file when it was last read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time this fit took</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tooth length per unit curvature (negative flips the teeth)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tooth tips</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Triangulation deflection (0 means 0.2 % of the faces' size)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Triangulation vertices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>True max deviation of OCC's curve (-1: not run)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Typed curvature vector at the end (towards the centre, length 1/radius; Condition = Curvature, From = Typed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Typed curvature vector at the start (towards the centre, length 1/radius; Condition = Curvature, From = Typed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Typed tangent direction at the end (From = Typed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Typed tangent direction at the start (From = Typed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unit normals at the vertices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Upper end of the colour range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Upper end of the range shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use Centre as the common corner (else the centroid of the split points; for N = 4 the crossing of the diagonals)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vertex indices, 3 per triangle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vertices of the triangulation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warnings of the last build</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weights not all equal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What fairing had to adjust</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the cross-check means: agreement with OpenCASCADE on the same system, or the distance to its own (different) interpolant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the fit had to adjust</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the fit had to adjust (e.g. the knot rule)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the shape holds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When and how the cross-check values were computed, or that they are pending</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When the OCC cross-check runs: AfterRecompute (right after the shape is delivered: when FreeCAD is idle again, or nurbs_wb.run_crosschecks() in a script), WithRecompute (as part of the recompute), OnDemand (nurbs_wb.run_crosschecks(obj))</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where the end's tangent and curvature come from: Estimated from the points, Typed (EndTangent, EndCurvature), Edge (EndEdge: matched to that edge where it touches the curve)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where the start's tangent and curvature come from: Estimated from the points, Typed (StartTangent, StartCurvature), Edge (StartEdge: matched to that edge where it touches the curve)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where the tangents came from</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Whether a curvature-continuous (G2) assembly exists</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Whether the data file was read, or why not</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Which end of EndEdge the blend enters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Which end of StartEdge the blend leaves from: Auto (the ends of the two edges nearest each other), First, Last</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Winding rule: one extra point per convex section (strongly varying curvature)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fixed = Count points; winding = the winding rule per convex section; tolerance = smallest count meeting the tolerances</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none = fewest poles (locally minimal); curvature / jerk = the fairest curve within the tolerance (least second / third derivative energy)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>same-system (OCC given our parameters and end derivatives: poles must agree) or occ-defaults (OCC's own interpolant: shape deviation only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tau_0, tau_1 for Magnitudes = Custom (the lengths of the end derivatives)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tau_0, tau_1 used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tau_0, tau_M for Magnitudes = Custom</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>u of the sorted v-curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v of the sorted u-curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>λ used by the improved twist (-1 if none)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB</name>
    <message>
        <source>  lambda = %.7g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (round-off).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%d boundary edges: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%d data points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%d points (%s spacing, count: %s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%d tangent edge(s), %d typed point tangent(s); %d handle(s) shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%d vertices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%s has no edge: select one B-spline edge (or an object with one edge)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%s is open in edit mode, where EdgeN/VertexN number the sketch's geometry, not its shape: close the sketch and pick the vertices in the 3D view, or select the whole sketch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%s on %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%s: a PartDesign Body holds only PartDesign features, so the new object went %s; use it in the body %s through a shape binder (Part Design &gt; Create a shape binder)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(the last good %s is kept)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, poles to {pole} relative</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0.5 each (one value per edge, comma separated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1/3 distance + 2/3 angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A Points object (the file's points, as read now)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adini: twist of the corner Coons patch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adjacent edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An interpolated curve through the points (follows the file)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analyse curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analyse the selected faces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ask on each import (else: Edit &gt; Preferences &gt; NURBS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ask on each import of a point file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ask which on each import of a point file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Automatic range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Automatic range about 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ball orthogonal W=0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ball orthogonal W=1, the thesis recommendation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bessel (chord-length parabola) tangents</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bessel: bilinear extrapolation of the grid's patch twists</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Blend curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Boundary edges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CPD reflected at inflections</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot analyse: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Centre %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Centre at selected vertex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change a method or Cancel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change an option or Cancel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change the continuity, the degree or the edges, or Cancel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change the edges or options, or Cancel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change the map, the range, the faces or the reference, or Cancel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closed (last to first)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closed (periodic)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closed sections' seams</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare each recompute with OpenCASCADE's interpolant (off: faster)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare new curves and surfaces with opencascade's (on: crosscheck = afterrecompute; off: ondemand)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare with OCC now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compared with OpenCASCADE's own interpolant, a different {kind} (its own parameters and end conditions): {dev} mm apart at most ({rel} of the data's size). A difference is expected: it shows how much the chosen methods change the shape.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Condition</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Conics from one weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Constrained</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Constrained across</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Constrained ends</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Control-polygon curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corner twist (surfaces)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corner twist of new surfaces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cornu spiral (GCS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Count (fixed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cross-check new curves and surfaces with OpenCASCADE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cross-derivative magnitudes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crossing parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crossings along u: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crossings along v: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curvature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curvature (G2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curvature comb scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curvature map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curvature variation %.4g, length %.4g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curve: %s.%s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curves moved to the common parameters: %d (%s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curves to surface (OCC): max %.3g (relative %.3g)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curves: %d u x %d v   poles %d x %d</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Custom centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data parameters: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Defaults of new objects. Objects already in a document keep their settings; the task panels change them per object.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree %d, end speeds %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree across</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree across the curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree u</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degree v</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Deviation from the selection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ERROR: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edges set curvature too</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End curvature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End kept</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End magnitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End magnitudes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End magnitudes: none (unconstrained or closed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End magnitudes: start %.6g, end %.6g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End speeds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End tangent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End vertex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End-derivative magnitudes of new curves and surfaces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Energy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exact NURBS circle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Extra point per section</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Face analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Faces the fill is G1 to (the Multi-span scheme)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fair curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Faired curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Farin simple, 1.2c/Delta</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Farin simple, a = b = 1.2c</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitted curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Free</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>G1 factors at the centre, per patch: first %s; second %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>G2: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grid: %d rows x %d columns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import Bézier patches (.bpt)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import a point file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import the points as:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interpolate curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interpolate surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interpolated curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interpolated surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Join %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knot vector of new curves and surfaces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knots added per span</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest gap between crossing curves: %.3g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Least-squares curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Legend</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Limit λ (improved twist)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Longest tooth of a new curvature comb, % of the shape's size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Longest tooth of a new curvature comb, as a share of the size of the shape it is drawn on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Magnitudes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Map the distance to the selected faces or points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max positional error: %.4g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max relative curvature error: %.3f %%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moving curves to them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N edges forming a closed loop (odd N; N = 4 only with collinear opposite spokes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N-sided fill</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS curve from data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neighbour faces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Network surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No comparison: OpenCASCADE could not build its interpolant ({note}).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No faces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No web browser could open the help page; it is the file %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal angle to the %s face: max %.3g deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not measured yet: CrossCheckState says when it runs (the CrossCheck property; Edit &gt; Preferences &gt; NURBS for new objects).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OCC cross-check</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OCC cross-check (%s): %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OCC cross-check: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OCC interpolant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OCC's interpolant through the same data points (Part.BSplineCurve.interpolate)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Options</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameterisation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameterisation across</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameterisation of new curves and surfaces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters u: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters v: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pick</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pick edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pick the adjacent edge in the 3D view (it must touch the curve's first point)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pick the adjacent edge in the 3D view (it must touch the curve's last point)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pick the edge in the 3D view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Points per row (0 = auto)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re-link data file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resample curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resampled curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rows from sketches/wires</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ruled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run OCC's approximate at the same tolerance and degree (slow for many points)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Same system as OpenCASCADE's interpolator (given our parameters and end derivatives): agrees to {dev} mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Same system as OpenCASCADE's interpolator, yet {dev} mm apart ({rel} of the data's size): this should not happen, please report it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seam moved: sections %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seam point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Section surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sections to surface (OCC): max %.3g (relative %.3g)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sections: %d   poles %d x %d (degree across %d)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select at least 2 sections (sketches, wires or edges) in order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select at most 2 faces: the neighbours along the first and the last section</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select the boundary edges of the hole first (3 or more edges forming a closed loop; %d selected)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show control net</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show control polygon</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show data parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show net and points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sketch construction lines</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Solid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source evaluated as: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spacing (resampled curves)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spacing condition: %.3g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spacing method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spacing method of new resampled curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Split parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start curvature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start kept</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start magnitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start tangent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start vertex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Strict (no fallback)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Swap u and v</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tangent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tangent (G1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tangent estimate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tangents at points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tangents: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %s cannot be built with these settings:
%s
%s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Through the point (G0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>To</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Toggle curvature comb</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turned round: sections %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Twist vectors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Twists (%s):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Twists: none (unconstrained)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Typed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use a larger tolerance, Refine or a lower end continuity, or Cancel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use a larger tolerance, another degree or other end conditions, or Cancel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the selected edges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the selected faces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the selected vertex as the centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Utah teapot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>W0RP used between %s (%s is undefined there)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>W0RP used on %d segments (%s is undefined there): %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>W0RP used on segment %s (%s is undefined there)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>W0RP used on segments %s (%s is undefined there)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>W=0 relaxed circular</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>W=0 relaxed planar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>W=1 segment magnitudes of the chord</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>W=2a, only where the tangents turn less than 36.9 deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>W=2b = Farin sophisticated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>W=2c</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warning: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What File &gt; Open and File &gt; Import make of a CSV, TXT or XYZ point file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What file &gt; open/import makes of a point file: a points object or an interpolated curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zebra stripe pairs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zebra stripes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>blend</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>boundary: max deviation from the edges %.3g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>centre system: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>centre used: (%.6g, %.6g, %.6g)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>centripetal (Lee)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>chord length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>circle orthogonal (Cripps &amp; Ball)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>circular arc lengths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>colour range from %.6g to %.6g (%s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>constant projected distance, the thesis recommendation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>data parameters as knots (de Boor), the thesis default</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>equal arc-length steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>equal steps of turning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>equally spaced</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>estimated: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>even curvature: int |C'''|^2 du, about int (dk/ds)^2 ds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>faired curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fill</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fitted curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>force orthogonality at the ends (Ball), the thesis recommendation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>force orthogonality on the cubic blend (W=0 unclamped), the default</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>geometric mean of ES, CL and Cent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>given at every point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>given where typed, else estimated: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>harmonic mean of ES, CL and Cent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>improved (thesis Ch.6): exact 4x4 influence system</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>internal edges: max gap %.3g, max normal angle %.3g deg (initial patches %.3g deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>into %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>least bending: int |C''|^2 du, about int k^2 ds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>least curvature variation, integral of (dk/ds)^2 ds (numerical)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>least-squares averaging (Piegl &amp; Tiller 9.68), the resampled rule where that is ill-conditioned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>least-squares averaging (Piegl &amp; Tiller 9.68-9.69)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>maximum inscribed area, strictly convex planar curves only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>means of p consecutive parameters (Piegl &amp; Tiller 9.8)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>means of p resampled parameters (Piegl &amp; Tiller 9.8)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>multi-span: degree %d, poles per patch %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>neighbour faces: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>neighbour faces: max normal angle %.3g deg (OCC); per edge: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>network surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not needed (no end or point tangents used)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>resampled curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>section surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>select a curve first (an interpolated, least-squares or resampled curve, or any object with one edge)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>select an edge (or an object with one edge) first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>select two edges, in order: the blend leaves the first and enters the second (%d selected)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shape</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>singular (even number of sides): solved where the spokes allow it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>solvable for any fill (odd number of sides)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>split parameters used: %s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tangent of the circle through three consecutive points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the parameterisation's own end values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>to the document's top level</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>total arc length of CA</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>total chord length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>typed curvature vector (towards the centre, 1/radius)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>typed tangent direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>values from %.6g to %.6g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>your own corner twists (typed, or dragged in the 3D view)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>your own end magnitudes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>your own end speeds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>your own parameter values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>zero twist (Ferguson)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_AnalyseCurve</name>
    <message>
        <source>Analyse curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Positional and curvature error of the selected edge (any curve: B-splines, lines, arcs, conics) against a reference edge or OCC's interpolant, with a curvature plot and the data parameters</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_ApproximateCurve</name>
    <message>
        <source>Least-squares B-spline through the selected sketch / vertices / Points object (nothing selected: choose a CSV/TXT/XYZ points file)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Least-squares curve</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_BlendCurve</name>
    <message>
        <source>Blend curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curve joining the nearest ends of the two selected edges with G1, G2 or G3 at each end (end speeds by the thesis's FO, Own, least curvature variation or typed), with its curvature comb</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_Circle</name>
    <message>
        <source>Exact NURBS circle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exact circle or arc as a rational quadratic B-spline (edit centre, radius, angles)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_Conic</name>
    <message>
        <source>Conics from one weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The report's four conics on P=(0,1),(2,3),(4,1): weight 0 line, 0.5 ellipse, 1 parabola, 2 hyperbola (edit Weight)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_ControlPolygonCurve</name>
    <message>
        <source>Bézier / B-spline / NURBS curve on control points: select a sketch or vertices (else the report's example polygon is used); switch CurveType to compare</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Control-polygon curve</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_EditPoints</name>
    <message>
        <source>Drag the data points (grid points) of the selected interpolated curve or surface in the 3D view; the curve, its control polygon and its curvature comb follow. Sketch points move through the sketch's solver.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit points</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_FaceAnalysis</name>
    <message>
        <source>Colour the selected faces by their Gaussian, mean or largest curvature, or by their deviation from a reference, with a legend and range controls</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curvature map</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_FairCurve</name>
    <message>
        <source>Fair curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make the selected B-spline edge fairer: the least curvature variation within a tolerance of the original, its ends kept G0, G1 or G2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_FitCurve</name>
    <message>
        <source>B-spline within a tolerance of the selected points (sketch, vertices, Points object, wire, or a CSV/TXT/XYZ file if nothing is selected): few poles, or the fairest curve within the tolerance; OCC's approximate side by side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit curve</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_GCSCurve</name>
    <message>
        <source>Cornu spiral (GCS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Generalised Cornu Spiral (arc length S, shape factor r, end curvatures) as a native B-spline within a stated tolerance; use it as a source for resampling</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_Help</name>
    <message>
        <source>Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How the NURBS workbench's commands, task panels, preferences and point files work (opens in the web browser)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_ImportBPT</name>
    <message>
        <source>Import Bézier patches (.bpt)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Newell .bpt file as native Bézier faces with a patch-continuity report</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_InterpolateCurve</name>
    <message>
        <source>B-spline through the selected sketch, vertices, Points object or wire (or a CSV/TXT/XYZ file if nothing is selected), with the chosen parameterisation, magnitude and knot methods</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interpolate curve</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_InterpolateSurface</name>
    <message>
        <source>B-spline surface through a point grid: the selected sketches, wires or edges (one per row) or a Points object, or a CSV grid file if nothing is selected; twist methods zero, Adini, Bessel and the improved twist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interpolate surface</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_NSidedFill</name>
    <message>
        <source>Fill the hole bounded by the selected edges (a closed loop of N edges, N odd) with N patches joined with G1 continuity (Lockyer 2006, ch. 7), and report the measured C0/G1 deviations; with faces selected too, the fill keeps the edges exactly (multi-span B-spline patches) and is G1 to those faces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N-sided fill</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_NetworkSurface</name>
    <message>
        <source>Network surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Surface through a network of curves (sketches, wires, edges; any order and direction): the curves are split into two directions by where they cross, and every curve lies on the surface exactly (Gordon's Boolean sum). Optional: select faces (FaceN) along a boundary curve to meet them tangentially</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_NurbsCurve</name>
    <message>
        <source>NURBS curve from data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS curve from poles, weights and a flat knot vector (starts with the report's exact circle; edit the data in the property editor)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_RelinkDataFile</name>
    <message>
        <source>Confirm the points/grid/patch file of the selected objects (or of every object whose file was not read when the document was opened), or choose another file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re-link data file</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_ResampleCurve</name>
    <message>
        <source>Resample curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Space points on the selected edge (distance, angle, weighted, MIA, CPD, ICPD), choose their number (fixed, winding rule or tolerance), interpolate and show the errors</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_SectionSurface</name>
    <message>
        <source>Section surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Surface through the selected sections in pick order (sketches, wires, edges; open or closed): every section lies on it exactly. Optional: select a face (FaceN) to start tangent to it, a second one to end tangent to it. Loft options (closed, ruled, solid, seams) and the thesis's parameterisations across</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_ShowParameters</name>
    <message>
        <source>Show data parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table of the data points of the selected curve and their parameters s_k, counted from 1 (curves without data points: the points at the knots), with the end magnitudes and the OCC cross-check of interpolated curves</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_Teapot</name>
    <message>
        <source>The Utah teapot: 32 bicubic Bézier patches, with the continuity of its patch edges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Utah teapot</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_ToggleCurvatureComb</name>
    <message>
        <source>Show a curvature comb on the selected edges (iso-curves for faces); run again on the same selection to remove it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Toggle curvature comb</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>NurbsWB_Zebra</name>
    <message>
        <source>Reflection stripes on the selected faces: continuous across G1 joins, without kinks across G2 joins</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zebra stripes</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Workbench</name>
    <message>
        <source>&amp;NURBS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Face analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fill</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fundamentals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interpolated B-spline curves and surfaces through points: parameterisation, derivative magnitudes, knots, spacing, twists and continuity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joins</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS Interpolation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS data files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS face analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS fill</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS fitting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS fundamentals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS joins</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS quality</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS spacing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NURBS surfaces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quality</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spacing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Surfaces</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
