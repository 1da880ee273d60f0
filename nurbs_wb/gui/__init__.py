"""The GUI: commands, task panels and view providers (docs/design.md#freecad-conventions).

Modules:

* ``analysis_commands`` -- *Curvature map* and *Zebra stripes* on faces.
* ``analysis_panel`` -- task panel "Analyse curve": errors against a reference, curvature plot.
* ``analysis_taskpanel`` -- task panel of the face analysis: map, range, reference, legend.
* ``blend_commands`` -- *Blend curve* between two selected edges, with its comb.
* ``blend_taskpanel`` -- task panel of the blend curve.
* ``command_base`` -- what the commands share: the selection as links, errors, file dialogs,
  one undo step.
* ``curve_commands`` -- *Interpolate curve* and *Show data parameters*.
* ``curve_surface_taskpanels`` -- task panels of the section and network surfaces.
* ``curve_taskpanel`` -- task panel of the interpolated curve.
* ``demo_views`` -- screenshots of the demo document for the report (a GUI test module).
* ``fit_commands`` -- *Fit curve* and *Fair curve*.
* ``fit_taskpanel`` -- task panels of the fitted and the faired curve (tolerance, energy,
  ends, deviation plot, OCC side by side).
* ``end_conditions_section`` -- the end-condition section of the curve panel (conditions,
  typed vectors, edges picked in the 3D view, seam, point tangents).
* ``fill_commands`` -- *N-sided fill*.
* ``fill_taskpanel`` -- task panel of the N-sided fill.
* ``preview`` -- debounced task-panel previews off the keystroke path.
* ``progress`` -- progress dialog, status bar and cancel of long jobs; the idle scheduler.
* ``quality_commands`` -- *Toggle curvature comb* and *Analyse curve*.
* ``spacing_commands`` -- *Cornu spiral (GCS)* and *Resample curve*.
* ``spacing_taskpanel`` -- task panel of the resampled curve.
* ``surface_commands`` -- *Interpolate surface*, *Section surface*, *Network surface*.
* ``surface_taskpanel`` -- task panel of the interpolated surface.
* ``taskpanel_base`` -- the one-object task panel: live preview, summary, OK/Cancel as one
  undo step.
* ``teaching_commands`` -- the fundamentals toolbar: control-polygon curve, NURBS curve,
  conics, circle, least squares, .bpt import, the teapot.
* ``vp_base`` -- what the view providers share: icon, no saved state, editing, Coin overlays.
* ``vp_blend_curve`` -- view provider of the blend curve.
* ``vp_curvature_comb`` -- view provider drawing the curvature comb.
* ``vp_face_analysis`` -- view provider drawing the face analysis maps, zebra stripes and
  legend.
* ``vp_curve_surfaces`` -- view providers of the section and network surfaces (control net).
* ``vp_interpolated_curve`` -- view provider of the interpolated curve (control polygon, data
  points, tangent handles).
* ``vp_fitted_curve`` -- view providers of the fitted curve (data points coloured by
  deviation) and the faired curve.
* ``vp_interpolated_surface`` -- view provider of the interpolated surface (control net, data
  points).
* ``vp_nsided_fill`` -- view provider of the N-sided fill.
* ``vp_spacing`` -- view providers of the GCS curve and the resampled curve.
* ``vp_teaching`` -- view provider of the teaching objects.
* ``workbench`` -- registers the command modules, builds toolbars, menus and the context menu.
"""
