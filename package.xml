<?xml version="1.0" encoding="UTF-8" standalone="no" ?>
<package format="1" xmlns="https://wiki.freecad.org/Package_Metadata">
  <name>NURBS Interpolation Workbench</name>
  <description>Interpolated B-spline curves and surfaces through a designer's points with real control over their quality: parameterisations (chord length, centripetal, circular arc, Farin, Ball's orthogonal W=0/W=1/W=2 family, CO), derivative magnitudes (including force-orthogonality), knot placement, constant-projected-distance point spacing, twist-vector estimation (zero, Adini, Bessel, improved), G1 N-sided fills, curvature combs, OCC cross-checks, and the Bezier/NURBS fundamentals with the Utah teapot.</description>
  <version>0.1.0</version>
  <date>2026-12-12</date>
  <maintainer email="nurbs-wb@users.noreply.github.com">NURBS Workbench developers</maintainer>
  <license file="LICENSE">LGPL-2.1-or-later</license>
  <url type="repository" branch="main">https://github.com/nurbs-wb/NurbsWB</url>
  <url type="bugtracker">https://github.com/nurbs-wb/NurbsWB/issues</url>
  <url type="readme">https://github.com/nurbs-wb/NurbsWB/blob/main/README.md</url>
  <icon>resources/icons/NurbsWB.svg</icon>
  <content>
    <workbench>
      <name>NURBS Interpolation</name>
      <classname>NurbsWorkbench</classname>
      <subdirectory>./</subdirectory>
      <icon>resources/icons/NurbsWB.svg</icon>
      <freecadmin>0.20.0</freecadmin>
      <depend type="python">numpy</depend>
      <depend type="python">scipy</depend>
      <tag>nurbs</tag>
      <tag>bspline</tag>
      <tag>interpolation</tag>
      <tag>surfaces</tag>
    </workbench>
  </content>
</package>
