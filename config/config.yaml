# gearfault — full reproduction of the thesis (default configuration).
#
# SI units, unit-suffixed keys (_m, _hz, _kg, _n_m); angles in degrees where the key ends in _deg.
# Every key is described, with its unit, in workflow/schemas/config.schema.yaml
# and in docs/config-reference.md. Unknown keys are errors.

gearsets:
  thesis_simulation:
    description: "Thesis Table 3.5, 28/36/100 (chapter 3 simulations)"
    n_teeth_sun: 28
    n_teeth_planet: 36
    n_teeth_ring: 100
    n_planets: 3
    fixed_member: ring
    input_member: sun
    input_direction: cw          # planets then turn counter-clockwise, as in thesis section 3.2.2.4
    # (Z_s + Z_r)/N = 128/3 is not an integer: equally spaced planets cannot be
    # assembled. The thesis uses the set anyway (docs/ERRATA.md E-MP-5).
    allow_unassemblable: true
    radii:
      base_radius_sun_m: 0.0255
      base_radius_planet_m: 0.0327
      base_radius_ring_m: 0.0909
      tip_radius_sun_m: 0.0302
      tip_radius_planet_m: 0.0382
      tip_radius_ring_m: 0.0978  # printed as the ring "root" radius; it is its tip radius (E-MP-3)
      pressure_angle_sun_deg: 24.6
      pressure_angle_ring_deg: 24.6
      planet_base_thickness_m: 0.0057072  # as printed; equals the planet base pitch (E-MP-4)
  thesis_rig:
    description: "Thesis Table 4.1, 23/24/73 (Coventry rig, chapters 4-7); profile shifted, module assumed 2 mm"
    n_teeth_sun: 23
    n_teeth_planet: 24
    n_teeth_ring: 73
    n_planets: 3
    fixed_member: ring
    input_member: sun
    input_direction: cw
    module:
      module_m: 0.002
      pressure_angle_deg: 20.0
      centre_distance_m: 0.049   # Z_s + 2 Z_p = 71 != 73: profile shift to a common centre distance (E-K-4)

kinematics:
  gearsets: [thesis_simulation, thesis_rig]
  operating_points:
    thesis_simulation: {sun_speed_hz: 6.0}      # 360 rpm sun (section 3.2.2.7)
    thesis_rig: {carrier_speed_hz: 6.0012}      # from the printed mesh frequency 438.09 Hz / 73
  consistency_rtol: 0.01

modal_table:
  n_planets: [3, 4, 5]
  reference_rtol: 0.001
  model:                      # Lin & Parker (1999) Table 1 = thesis Table 3.1, in SI (E-LP-1)
    mass_carrier_kg: 5.43
    mass_ring_kg: 2.35
    mass_sun_kg: 0.4
    mass_planet_kg: 0.66
    inertia_carrier_kg: 6.29
    inertia_ring_kg: 3.0
    inertia_sun_kg: 0.39
    inertia_planet_kg: 0.61
    mesh_stiffness_sun_n_m: 5.0e+8
    mesh_stiffness_ring_n_m: 5.0e+8
    bearing_stiffness_carrier_n_m: 1.0e+8   # missing from the thesis's table, required
    bearing_stiffness_ring_n_m: 1.0e+8
    bearing_stiffness_sun_n_m: 1.0e+8
    bearing_stiffness_planet_n_m: 1.0e+8
    torsional_stiffness_carrier_n_m: 0.0
    torsional_stiffness_ring_n_m: 1.0e+9    # acts on u = r theta (N/m), not N m/rad
    torsional_stiffness_sun_n_m: 0.0
    pressure_angle_sun_deg: 24.6
    pressure_angle_ring_deg: 24.6

mesh_phasing:
  gearsets: [thesis_simulation, thesis_rig]
  base_pitch: planet

figures:
  dpi: 120
  format: png
