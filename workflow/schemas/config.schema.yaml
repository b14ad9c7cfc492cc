# JSON Schema (draft 2020-12, written in YAML) for gearfault's workflow config.
# Every leaf key has a `type`, a `unit` ("1" for dimensionless, "-" for labels)
# and a `description`. Unknown keys are errors (additionalProperties: false).
# gearfault.io.config validates against this file and prints one-line errors
# that name the key; docs/config-reference.md is generated from it.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: gearfault workflow configuration
type: object
additionalProperties: false
$defs:
  speed:
    type: number
    unit: Hz
    exclusiveMinimum: 0
    description: Rotation speed in revolutions per second.
  gearset:
    type: object
    unit: "-"
    description: A planetary gear set (tooth counts, planets, geometry as radii or module, arrangement).
    additionalProperties: false
    required: [n_teeth_sun, n_teeth_planet, n_teeth_ring, n_planets]
    properties:
      description:
        type: string
        unit: "-"
        description: Free text shown in artefacts and figures.
        default: ""
      n_teeth_sun:
        type: integer
        unit: "1"
        minimum: 3
        description: Number of sun teeth Z_s.
      n_teeth_planet:
        type: integer
        unit: "1"
        minimum: 3
        description: Number of teeth of each planet Z_p.
      n_teeth_ring:
        type: integer
        unit: "1"
        minimum: 3
        description: Number of ring teeth Z_r (internal gear).
      n_planets:
        type: integer
        unit: "1"
        minimum: 3
        description: Number of planets N (at least 3).
      planet_angles_deg:
        type: [array, "null"]
        unit: deg
        items: {type: number}
        description: Planet positions counter-clockwise from planet 1 (first = 0); null for equal spacing.
        default: null
      fixed_member:
        type: string
        unit: "-"
        enum: [ring, sun, carrier]
        description: Member held stationary.
        default: ring
      input_member:
        type: string
        unit: "-"
        enum: [sun, carrier, ring]
        description: Driven member.
        default: sun
      input_direction:
        type: string
        unit: "-"
        enum: [cw, ccw]
        description: Sense of rotation of the input member (thesis Table 3.4).
        default: cw
      allow_nonconcentric:
        type: boolean
        unit: "-"
        description: Accept different sun-planet and ring-planet centre distances instead of an error.
        default: false
      allow_unassemblable:
        type: boolean
        unit: "-"
        description: Accept planet angles that violate the assembly condition, and neighbouring planets whose tip circles overlap (needed by the thesis's 28/36/100 set).
        default: false
      radii:
        type: object
        unit: "-"
        description: Geometry as tabulated radii (thesis Table 3.5). Give either `radii` or `module`.
        additionalProperties: false
        required: [base_radius_sun_m, base_radius_planet_m, base_radius_ring_m, tip_radius_sun_m,
                   tip_radius_planet_m, tip_radius_ring_m, pressure_angle_sun_deg, pressure_angle_ring_deg]
        properties:
          base_radius_sun_m: {type: number, unit: m, exclusiveMinimum: 0, description: Sun base-circle radius.}
          base_radius_planet_m: {type: number, unit: m, exclusiveMinimum: 0, description: Planet base-circle radius.}
          base_radius_ring_m: {type: number, unit: m, exclusiveMinimum: 0, description: Ring base-circle radius.}
          tip_radius_sun_m: {type: number, unit: m, exclusiveMinimum: 0, description: Sun tip radius.}
          tip_radius_planet_m: {type: number, unit: m, exclusiveMinimum: 0, description: Planet tip radius.}
          tip_radius_ring_m:
            type: number
            unit: m
            exclusiveMinimum: 0
            description: Ring tip (inner) radius; the thesis's Table 3.5 calls it the root radius.
          pressure_angle_sun_deg:
            type: number
            unit: deg
            exclusiveMinimum: 0
            exclusiveMaximum: 45
            description: Operating pressure angle of the sun-planet mesh.
          pressure_angle_ring_deg:
            type: number
            unit: deg
            exclusiveMinimum: 0
            exclusiveMaximum: 45
            description: Operating pressure angle of the ring-planet mesh.
          planet_base_thickness_m:
            type: [number, "null"]
            unit: m
            exclusiveMinimum: 0
            description: Planet tooth thickness on its base circle (needed for gamma_rs); null if unknown.
            default: null
      module:
        type: object
        unit: "-"
        description: Geometry from a module and profile shifts. Give either `radii` or `module`.
        additionalProperties: false
        required: [module_m, pressure_angle_deg]
        properties:
          module_m: {type: number, unit: m, exclusiveMinimum: 0, description: Module.}
          pressure_angle_deg:
            type: number
            unit: deg
            exclusiveMinimum: 0
            exclusiveMaximum: 45
            description: Standard (generating) pressure angle.
          centre_distance_m:
            type: [number, "null"]
            unit: m
            exclusiveMinimum: 0
            description: >-
              Operating centre distance; null for standard gears if concentric, else the ring-planet
              standard distance m (Z_r - Z_p)/2.
            default: null
          profile_shift_planet:
            type: [number, "null"]
            unit: "1"
            description: Planet profile-shift coefficient; null splits the sun-planet shift sum equally.
            default: null
          addendum_coefficient:
            type: number
            unit: "1"
            exclusiveMinimum: 0
            description: Addendum coefficient h_a.
            default: 1.0
  lumped_model:
    type: object
    unit: "-"
    description: Lumped-parameter planetary model parameters; the defaults are Lin & Parker's example (thesis Table 3.1, corrected).
    additionalProperties: false
    default: {}
    properties:
      mass_carrier_kg: {type: number, unit: kg, exclusiveMinimum: 0, default: 5.43, description: Carrier mass.}
      mass_ring_kg: {type: number, unit: kg, exclusiveMinimum: 0, default: 2.35, description: Ring mass.}
      mass_sun_kg: {type: number, unit: kg, exclusiveMinimum: 0, default: 0.4, description: Sun mass.}
      mass_planet_kg: {type: number, unit: kg, exclusiveMinimum: 0, default: 0.66, description: Planet mass.}
      inertia_carrier_kg: {type: number, unit: kg, exclusiveMinimum: 0, default: 6.29, description: Carrier I/r^2.}
      inertia_ring_kg: {type: number, unit: kg, exclusiveMinimum: 0, default: 3.0, description: Ring I/r^2.}
      inertia_sun_kg: {type: number, unit: kg, exclusiveMinimum: 0, default: 0.39, description: Sun I/r^2.}
      inertia_planet_kg: {type: number, unit: kg, exclusiveMinimum: 0, default: 0.61, description: Planet I/r^2.}
      mesh_stiffness_sun_n_m:
        {type: number, unit: N/m, exclusiveMinimum: 0, default: 5.0e+8, description: Sun-planet mesh stiffness.}
      mesh_stiffness_ring_n_m:
        {type: number, unit: N/m, exclusiveMinimum: 0, default: 5.0e+8, description: Ring-planet mesh stiffness.}
      bearing_stiffness_carrier_n_m:
        {type: number, unit: N/m, minimum: 0, default: 1.0e+8, description: Carrier bearing stiffness.}
      bearing_stiffness_ring_n_m:
        {type: number, unit: N/m, minimum: 0, default: 1.0e+8, description: Ring support stiffness.}
      bearing_stiffness_sun_n_m:
        {type: number, unit: N/m, minimum: 0, default: 1.0e+8, description: Sun bearing stiffness.}
      bearing_stiffness_planet_n_m:
        {type: number, unit: N/m, exclusiveMinimum: 0, default: 1.0e+8, description: Planet bearing stiffness.}
      torsional_stiffness_carrier_n_m:
        {type: number, unit: N/m, minimum: 0, default: 0.0, description: Carrier torsional support on u = r theta.}
      torsional_stiffness_ring_n_m:
        {type: number, unit: N/m, minimum: 0, default: 1.0e+9, description: Ring torsional support on u = r theta.}
      torsional_stiffness_sun_n_m:
        {type: number, unit: N/m, minimum: 0, default: 0.0, description: Sun torsional support on u = r theta.}
      pressure_angle_sun_deg:
        type: number
        unit: deg
        exclusiveMinimum: 0
        exclusiveMaximum: 45
        default: 24.6
        description: Sun-planet pressure angle.
      pressure_angle_ring_deg:
        type: number
        unit: deg
        exclusiveMinimum: 0
        exclusiveMaximum: 45
        default: 24.6
        description: Ring-planet pressure angle.
  operating_point:
    type: object
    unit: "-"
    description: One member speed (exactly one key).
    additionalProperties: false
    minProperties: 1
    maxProperties: 1
    properties:
      sun_speed_hz: {$ref: "#/$defs/speed"}
      carrier_speed_hz: {$ref: "#/$defs/speed"}
      ring_speed_hz: {$ref: "#/$defs/speed"}
properties:
  gearsets:
    type: object
    unit: "-"
    description: Gear sets by name; stages refer to them by that name.
    default: {}
    additionalProperties: {$ref: "#/$defs/gearset"}
  kinematics:
    type: object
    unit: "-"
    description: Stage `kinematics` -> results/verification/kinematics.nc.
    additionalProperties: false
    default: {}
    properties:
      gearsets:
        type: array
        unit: "-"
        items: {type: string}
        minItems: 1
        description: Gear sets to analyse (names under `gearsets`).
        default: [thesis_simulation, thesis_rig]
      operating_points:
        type: object
        unit: "-"
        description: Speed of each analysed gear set, by name.
        additionalProperties: {$ref: "#/$defs/operating_point"}
        default:
          thesis_simulation: {sun_speed_hz: 6.0}
          thesis_rig: {carrier_speed_hz: 6.0012}
      consistency_rtol:
        type: number
        unit: "1"
        exclusiveMinimum: 0
        maximum: 1
        description: Relative difference under which a printed thesis constant counts as consistent.
        default: 0.01
  modal_table:
    type: object
    unit: "-"
    description: Stage `modal-table` (Lin & Parker 1999) -> results/verification/modal_table.nc.
    additionalProperties: false
    default: {}
    properties:
      n_planets:
        type: array
        unit: "1"
        items: {type: integer, minimum: 3}
        minItems: 1
        description: Numbers of planets to analyse; published reference values exist for 3, 4 and 5.
        default: [3, 4, 5]
      reference_rtol:
        type: number
        unit: "1"
        exclusiveMinimum: 0
        description: Relative tolerance against Lin & Parker's published frequencies.
        default: 0.001
      model:
        $ref: "#/$defs/lumped_model"
  mesh_phasing:
    type: object
    unit: "-"
    description: Stage `mesh-phasing` (Parker & Lin 2004) -> results/verification/mesh_phasing.nc.
    additionalProperties: false
    default: {}
    properties:
      gearsets:
        type: array
        unit: "-"
        items: {type: string}
        minItems: 1
        description: Gear sets to analyse (names under `gearsets`).
        default: [thesis_simulation, thesis_rig]
      base_pitch:
        type: string
        unit: "-"
        enum: [planet, sun, ring]
        description: >-
          Base pitch used in eqs 3.68-3.70. `planet` is consistent with the construction; `sun`
          reproduces the thesis's |gamma_rs| = 0.2811 (docs/ERRATA.md E-MP-2).
        default: planet
  spur:
    type: object
    unit: "-"
    description: Stage `spur` (Parey et al. 2006 comparison) -> results/spur/{healthy,pitted,cracked}.nc.
    additionalProperties: false
    default: {}
    properties:
      cases:
        type: array
        unit: "-"
        items: {type: string, enum: [healthy, pitted, cracked]}
        minItems: 1
        description: Cases to simulate.
        default: [healthy, pitted, cracked]
      duration_s: {type: number, unit: s, exclusiveMinimum: 0, default: 0.42, description: Simulated time.}
      discard_s:
        type: number
        unit: s
        minimum: 0
        default: 0.06
        description: Initial time dropped from the analysis window (start-up transient).
      time_step_s:
        type: number
        unit: s
        exclusiveMinimum: 0
        default: 1.0e-6
        description: Fixed RK4 integration step.
      output_every:
        type: integer
        unit: "1"
        minimum: 1
        default: 10
        description: Store every n-th step (output rate 1/(n h)).
      n_harmonics_table:
        type: integer
        unit: "1"
        minimum: 1
        maximum: 15
        default: 5
        description: Mesh harmonics listed in the comparison table.
      convergence_steps_s:
        type: array
        unit: s
        items: {type: number, exclusiveMinimum: 0}
        minItems: 3
        default: [4.0e-6, 2.0e-6, 1.0e-6, 5.0e-7]
        description: Steps of the step-refinement study (healthy case, 0.03 s).
      pair:
        type: object
        unit: "-"
        description: Gear geometry (thesis Table 3.3).
        additionalProperties: false
        default: {}
        properties:
          n_teeth_pinion: {type: integer, unit: "1", minimum: 6, default: 20, description: Pinion teeth.}
          n_teeth_gear: {type: integer, unit: "1", minimum: 6, default: 21, description: Gear teeth.}
          module_m: {type: number, unit: m, exclusiveMinimum: 0, default: 0.01, description: Module.}
          pressure_angle_deg:
            {type: number, unit: deg, exclusiveMinimum: 0, exclusiveMaximum: 45, default: 20.0, description: Pressure angle.}
          face_width_m:
            {type: number, unit: m, exclusiveMinimum: 0, default: 0.015, description: Face width in contact (narrower gear).}
          addendum_coefficient: {type: number, unit: "1", exclusiveMinimum: 0, default: 1.0, description: Addendum h_a.}
          dedendum_coefficient: {type: number, unit: "1", exclusiveMinimum: 0, default: 1.4, description: Dedendum h_f.}
          youngs_modulus_pa: {type: number, unit: Pa, exclusiveMinimum: 0, default: 2.06e+11, description: Young's modulus.}
          poisson_ratio:
            {type: number, unit: "1", exclusiveMinimum: 0, exclusiveMaximum: 0.5, default: 0.3, description: Poisson's ratio.}
      model:
        type: object
        unit: "-"
        description: Dynamic parameters (Table 3.3; masses corrected from weights, E-DY-9).
        additionalProperties: false
        default: {}
        properties:
          mass_pinion_kg: {type: number, unit: kg, exclusiveMinimum: 0, default: 3.67, description: Pinion mass (36 N weight).}
          mass_gear_kg: {type: number, unit: kg, exclusiveMinimum: 0, default: 8.15, description: Gear mass (80 N weight).}
          inertia_motor_kg_m2:
            {type: number, unit: kg m2, exclusiveMinimum: 0, default: 0.1, description: Prime-mover inertia (assumed; not in the thesis).}
          inertia_load_kg_m2:
            {type: number, unit: kg m2, exclusiveMinimum: 0, default: 0.1, description: Load inertia (assumed; not in the thesis).}
          shaft_stiffness_pinion_n_m_rad:
            {type: number, unit: N m/rad, exclusiveMinimum: 0, default: 1917.0, description: Pinion shaft torsional stiffness.}
          shaft_stiffness_gear_n_m_rad:
            {type: number, unit: N m/rad, exclusiveMinimum: 0, default: 3383.0, description: Gear shaft torsional stiffness.}
          shaft_damping_pinion_n_m_s_rad:
            {type: number, unit: N m s/rad, minimum: 0, default: 0.268881, description: Pinion shaft damping.}
          shaft_damping_gear_n_m_s_rad:
            {type: number, unit: N m s/rad, minimum: 0, default: 0.357188, description: Gear shaft damping.}
          bearing_stiffness_pinion_n_m:
            {type: number, unit: N/m, exclusiveMinimum: 0, default: 1.0e+8, description: Pinion bearing stiffness.}
          bearing_stiffness_gear_n_m:
            {type: number, unit: N/m, exclusiveMinimum: 0, default: 1.0e+9, description: Gear bearing stiffness.}
          bearing_damping_pinion_n_s_m:
            {type: number, unit: N s/m, minimum: 0, default: 8740.15, description: Pinion bearing damping.}
          bearing_damping_gear_n_s_m:
            {type: number, unit: N s/m, minimum: 0, default: 8740.15, description: Gear bearing damping.}
          mesh_damping_ratio:
            {type: number, unit: "1", minimum: 0, default: 0.07, description: "zeta of c_m = 2 zeta sqrt(k_m m_e) (assumed)."}
          drive_torque_n_m: {type: number, unit: N m, minimum: 0, default: 200.0, description: Drive torque.}
          pinion_speed_hz: {type: number, unit: Hz, exclusiveMinimum: 0, default: 16.666666666666668, description: Pinion speed (1000 rpm).}
          backlash_m: {type: number, unit: m, default: 1.0e-4, description: Backlash along the line of action (>= 0; assumed).}
          gear_error_m:
            {type: number, unit: m, minimum: 0, default: 2.0e-6, description: Amplitude of the gear (transmission) error at the mesh frequency (assumed).}
      pitting:
        type: object
        unit: "-"
        description: Pit on pinion tooth 0 (case `pitted`); pulse of eq 3.43 (parameters assumed).
        additionalProperties: false
        default: {}
        properties:
          radius_m: {type: number, unit: m, exclusiveMinimum: 0, default: 0.104, description: Radius of the pit on the pinion.}
          length_m: {type: number, unit: m, exclusiveMinimum: 0, default: 0.001, description: Pit length b along the profile.}
          width_m: {type: number, unit: m, exclusiveMinimum: 0, default: 0.005, description: Pit width f along the face.}
          height_m: {type: number, unit: m, exclusiveMinimum: 0, default: 5.0e-6, description: Pulse height k.}
          damping_ratio:
            {type: number, unit: "1", exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.1, description: Pulse damping ratio.}
      crack:
        type: object
        unit: "-"
        description: Root crack on pinion tooth 0 (case `cracked`).
        additionalProperties: false
        default: {}
        properties:
          depth_ratio:
            type: number
            unit: "1"
            default: 0.3
            description: Crack depth over tooth thickness a/h, in [0, 0.8).
      stiffness_profile_shifts:
        type: array
        unit: "1"
        items: {type: number}
        default: [0.3, 0.0, -0.3]
        description: Profile shifts X_1 = -X_2 for the mesh-stiffness figures (thesis Figs 3.15-3.17).
      crack_depth_ratios:
        type: array
        unit: "1"
        items: {type: number}
        default: [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7]
        description: Crack depths of the stiffness-against-depth study.
  planetary:
    type: object
    unit: "-"
    description: Stage `planetary` (fault simulations) -> results/planetary/{model}_{case}.nc and the sideband table.
    additionalProperties: false
    default: {}
    properties:
      gearset:
        type: string
        unit: "-"
        description: Gear set to simulate (a name under `gearsets`; ring fixed, sun input).
        default: thesis_simulation
      models:
        type: array
        unit: "-"
        items: {type: string, enum: [rotational, nonlinear]}
        minItems: 1
        description: Models to run (purely rotational, 15-DOF nonlinear).
        default: [rotational, nonlinear]
      cases:
        type: array
        unit: "-"
        items: {type: string, enum: [healthy, sun_crack, planet_crack]}
        minItems: 1
        description: Fault cases.
        default: [healthy, sun_crack, planet_crack]
      model:
        $ref: "#/$defs/lumped_model"
      sun_speed_hz: {type: number, unit: Hz, exclusiveMinimum: 0, default: 6.0, description: Sun speed (360 rpm).}
      input_torque_n_m: {type: number, unit: N m, minimum: 0, default: 100.0, description: Torque on the sun (assumed; not in the thesis).}
      damping_model:
        type: string
        unit: "-"
        enum: [stiffness, modal, mass]
        default: stiffness
        description: Damping of the rotational model (the 15-DOF model is always stiffness proportional on its deformations).
      damping_ratio: {type: number, unit: "1", minimum: 0, default: 0.02, description: Damping ratio at the reference frequency.}
      damping_reference_hz: {type: number, unit: Hz, exclusiveMinimum: 0, default: 3000.0, description: Reference frequency of the damping ratio.}
      crack_depth_ratio: {type: number, unit: "1", default: 0.3, description: "Root-crack depth a/h of the faulty sun or planet tooth, in [0, 0.8)."}
      faulty_sun_tooth: {type: integer, unit: "1", minimum: 0, default: 0, description: Cracked sun tooth (case sun_crack).}
      faulty_planet: {type: integer, unit: "1", minimum: 0, default: 0, description: Cracked planet, zero based (case planet_crack).}
      faulty_planet_tooth: {type: integer, unit: "1", minimum: 0, default: 0, description: Cracked tooth of that planet.}
      stiffness_form:
        type: string
        unit: "-"
        enum: [geometry, fourier]
        default: geometry
        description: Mesh stiffness from the gear geometry, or its Fourier series (thesis's 15 harmonics).
      n_harmonics: {type: integer, unit: "1", minimum: 1, default: 15, description: Harmonics of the Fourier form.}
      points_per_mesh: {type: integer, unit: "1", minimum: 16, default: 64, description: Mesh-stiffness table points per mesh period.}
      face_width_m: {type: number, unit: m, exclusiveMinimum: 0, default: 0.02, description: Face width for the tooth-stiffness shape (the curve is scaled to the mean stiffness).}
      rho_inf: {type: number, unit: "1", minimum: 0, maximum: 1, default: 0.8, description: Generalized-alpha spectral radius.}
      transient_s: {type: number, unit: s, minimum: 0, default: 0.1, description: Simulated time dropped before the analysis window.}
      carrier_revolutions: {type: integer, unit: "1", minimum: 1, default: 2, description: Analysis window in carrier revolutions.}
      output_rate_hz: {type: number, unit: Hz, exclusiveMinimum: 0, default: 20000.0, description: Sampling rate of the stored responses.}
      rotational_step_s: {type: number, unit: s, exclusiveMinimum: 0, default: 6.25e-7, description: Step of the rotational model (the default keeps the acceleration output within 1 % RMS of a converged run on every DOF).}
      nonlinear_step_s: {type: number, unit: s, exclusiveMinimum: 0, default: 1.25e-6, description: Step of the 15-DOF model (the default keeps the acceleration output within 1 % RMS of a converged run on every DOF).}
      newton_tol: {type: number, unit: "1", exclusiveMinimum: 0, default: 1.0e-7, description: Newton tolerance relative to the largest generalised force.}
      sideband_harmonics: {type: integer, unit: "1", minimum: 1, default: 20, description: Mesh harmonics k of the sideband table.}
      sideband_l_max: {type: integer, unit: "1", minimum: 0, default: 8, description: Largest |l| (carrier orders) of k f_m + l f_c + p f_s.}
      sideband_p_max: {type: integer, unit: "1", minimum: 0, default: 3, description: Largest |p| (sun orders).}
      sideband_r_max: {type: integer, unit: "1", minimum: 0, default: 2, description: Largest |r| (orders of the planet-fault frequency f_m/Z_p).}
      sideband_rise_factor: {type: number, unit: "1", exclusiveMinimum: 1, default: 1.5, description: Faulty/healthy amplitude ratio for a line to count as risen.}
  measured:
    type: object
    unit: "-"
    description: Measured-data path -> results/{rig,tsa,spectra,cwt}/{condition}.nc (synthetic rig by default).
    additionalProperties: false
    default: {}
    properties:
      source:
        type: string
        unit: "-"
        enum: [synthetic, recordings]
        default: synthetic
        description: Generate the built-in synthetic rig, or read the recordings listed under `recordings`.
      gearset: {type: string, unit: "-", default: thesis_rig, description: Gear set of the gearbox (a name under `gearsets`).}
      rig:
        type: string
        unit: "-"
        enum: [dynamic, analytic]
        default: dynamic
        description: "Which synthetic rig makes the recordings: `dynamic` simulates the gearbox with the rotational planetary model and carries its mesh forces through the ring, bearing and housing path to the sensor (gearfault.rig.dynamic, parameters under `dynamic_rig`); `analytic` writes down mesh harmonics, a transmission window and fault impacts (gearfault.rig.synthetic, parameters `speed_fluctuation` and `snr_db`)."
      conditions:
        type: array
        unit: "-"
        items: {type: string}
        minItems: 1
        default: [healthy, mild_pitting, severe_pitting, chipped_tooth, missing_tooth]
        description: "Conditions to process (the thesis's five by default; the dynamic rig also knows root_crack, the analytic one sun_fault and ring_fault); with `recordings`, the keys used there."
      fault_location: {type: string, unit: "-", enum: [planet, sun, ring], default: planet, description: "Member whose tooth carries the dynamic rig's fault (the thesis's faults are on a planet)."}
      compare_rigs:
        type: [array, "null"]
        unit: "-"
        items: {type: string, enum: [dynamic, analytic]}
        default: null
        description: "Synthetic rigs whose FS-TAR chain (recording to localisation, under results/comparison/<rig>/) the reproduction table sets beside this run's data; null takes the other synthetic rig (none with recordings), [] none."
      seed: {type: integer, unit: "1", minimum: 0, default: 20261214, description: Seed of the synthetic rig's numpy Generator.}
      duration_s: {type: number, unit: s, exclusiveMinimum: 0, default: 8.2, description: Length of each synthetic recording.}
      carrier_speed_hz: {type: number, unit: Hz, exclusiveMinimum: 0, default: 6.0, description: Synthetic rig carrier speed.}
      speed_fluctuation: {type: number, unit: "1", minimum: 0, exclusiveMaximum: 0.5, default: 0.01, description: "Relative amplitude of the analytic rig's sinusoidal speed fluctuation (the dynamic rig's is `dynamic_rig.speed_fluctuation`)."}
      snr_db: {type: number, unit: dB, default: 20.0, description: "Signal-to-noise ratio of the analytic rig (the dynamic rig's is `dynamic_rig.snr_db`)."}
      dynamic_rig:
        type: object
        unit: "-"
        additionalProperties: false
        default: {}
        description: "The dynamic rig (measured.rig = dynamic): gearbox, faults, transfer path and measurement chain. Values the thesis gives are its own (Table 4.1 masses, section 4.1 pit width); the rest are stated assumptions; the noise levels are the calibration against the thesis's RSS/SSS (docs/user-guide.md)."
        properties:
          input_torque_n_m: {type: number, unit: N m, minimum: 0, default: 30.0, description: Mean torque on the sun (the thesis does not state the load).}
          face_width_m: {type: number, unit: m, exclusiveMinimum: 0, default: 0.02, description: Face width of every gear (assumed).}
          mass_sun_kg: {type: number, unit: kg, exclusiveMinimum: 0, default: 0.309, description: Sun mass (Table 4.1).}
          mass_planet_kg: {type: number, unit: kg, exclusiveMinimum: 0, default: 0.605, description: Mass of one planet (Table 4.1's 1816 g for the three).}
          mass_ring_kg: {type: number, unit: kg, exclusiveMinimum: 0, default: 1.224, description: Ring mass (Table 4.1).}
          mass_carrier_kg: {type: number, unit: kg, exclusiveMinimum: 0, default: 1.5, description: Carrier mass (assumed).}
          inertia_sun_kg_m2: {type: number, unit: kg m2, exclusiveMinimum: 0, default: 1.06e-4, description: Sun moment of inertia (a disc of its mass and tip radius).}
          inertia_planet_kg_m2: {type: number, unit: kg m2, exclusiveMinimum: 0, default: 2.23e-4, description: Planet moment of inertia (likewise).}
          inertia_carrier_kg_m2: {type: number, unit: kg m2, exclusiveMinimum: 0, default: 2.7e-3, description: Carrier moment of inertia (assumed).}
          inertia_ring_kg_m2: {type: number, unit: kg m2, exclusiveMinimum: 0, default: 6.5e-3, description: Ring moment of inertia (a thin ring at its pitch radius).}
          ring_support_stiffness_n_m: {type: number, unit: N/m, exclusiveMinimum: 0, default: 1.0e+9, description: Torsional support of the fixed ring, along its base circle.}
          gear_damping_ratio: {type: number, unit: "1", minimum: 0, default: 0.03, description: Modal damping ratio of the gear train's modes.}
          pit_width_m: {type: number, unit: m, exclusiveMinimum: 0, default: 0.007, description: Width of the pits along the face (thesis section 4.1).}
          mild_pit_length_m: {type: number, unit: m, exclusiveMinimum: 0, default: 0.0005, description: Radial extent of the mildly pitted band round the pitch circle (assumed; the thesis gives the depth, 0.04 mm).}
          severe_pit_length_m: {type: number, unit: m, exclusiveMinimum: 0, default: 0.0015, description: The same for severe pitting (assumed; thesis depth 0.11 mm).}
          chip_width_m: {type: number, unit: m, exclusiveMinimum: 0, default: 0.01, description: Width of the chipped corner along the face (assumed).}
          chip_height_m: {type: number, unit: m, exclusiveMinimum: 0, default: 0.0012, description: Radial extent of the chip from the tip (assumed).}
          crack_depth_ratio: {type: number, unit: "1", minimum: 0, exclusiveMaximum: 0.8, default: 0.3, description: Root-crack depth over tooth thickness (condition root_crack).}
          planet_fault_flanks: {type: string, unit: "-", enum: [both, ring, sun], default: both, description: The planet tooth's flanks a planet fault acts on.}
          bearing_path_gain: {type: number, unit: "1", minimum: 0, default: 0.3, description: Weight of the carrier-bearing route against a planet beneath the sensor.}
          direct_path_gain_m_s2_per_n: {type: number, unit: m s-2 N-1, minimum: 0, default: 0.1, description: "Accelerance of the ring segment beneath the sensor to the dynamic ring-mesh force of a planet there (assumed: flat, the segment's mass line); 0 for no direct route."}
          direct_path_decay_rad: {type: number, unit: rad, exclusiveMinimum: 0, default: 0.3, description: Angle round the ring over which the direct route falls by 1/e (assumed).}
          random_force_rms_n: {type: number, unit: N, minimum: 0, default: 50.0, description: "RMS of the white random part of every ring-mesh force in the record's band (roughness, friction, oil film; independent per planet): the innovations of the TSA's models. The calibration against the thesis's RSS/SSS (docs/user-guide.md)."}
          sensor_angle_rad: {type: number, unit: rad, default: 0.0, description: Angle of the sensor on the ring from planet 0's position at t = 0 (counter-clockwise).}
          housing_modes:
            type: array
            unit: "-"
            minItems: 1
            default:
              - {frequency_hz: 2950.0, damping_ratio: 0.02, gain_m_s2_per_n: 0.02, path_decay_rad: 1.5}
              - {frequency_hz: 5350.0, damping_ratio: 0.025, gain_m_s2_per_n: 0.015, path_decay_rad: 1.0}
              - {frequency_hz: 6480.0, damping_ratio: 0.02, gain_m_s2_per_n: 0.015, path_decay_rad: 0.8}
              - {frequency_hz: 7950.0, damping_ratio: 0.03, gain_m_s2_per_n: 0.012, path_decay_rad: 0.65}
              - {frequency_hz: 9550.0, damping_ratio: 0.03, gain_m_s2_per_n: 0.01, path_decay_rad: 0.55}
            description: "Structural modes of the housing at the sensor (assumed: the thesis does not measure them; placed near mesh harmonics 7, 12, 15, 18 and 22, which dominate its healthy model PSD). Higher modes die out sooner round the ring (path_decay_rad)."
            items:
              type: object
              unit: "-"
              description: One structural mode.
              additionalProperties: false
              required: [frequency_hz, damping_ratio, gain_m_s2_per_n]
              properties:
                frequency_hz: {type: number, unit: Hz, exclusiveMinimum: 0, description: Natural frequency.}
                damping_ratio: {type: number, unit: "1", exclusiveMinimum: 0, exclusiveMaximum: 1, description: Modal damping ratio.}
                gain_m_s2_per_n: {type: number, unit: m s-2 N-1, exclusiveMinimum: 0, description: "Modal accelerance gain (acceleration per newton above the resonance)."}
                path_decay_rad: {type: number, unit: rad, exclusiveMinimum: 0, default: 1.0, description: Angle over which a ring-mesh force's contribution to the mode falls by 1/e round the ring.}
          snr_db: {type: number, unit: dB, default: 40.0, description: "White noise of the sensor and its amplifier, relative to the gear vibration (the machine's own random vibration is random_force_rms_n)."}
          speed_fluctuation: {type: number, unit: "1", minimum: 0, exclusiveMaximum: 0.2, default: 0.003, description: RMS of the slow random speed fluctuation.}
          load_fluctuation: {type: number, unit: "1", minimum: 0, exclusiveMaximum: 0.5, default: 0.02, description: RMS of the slow random load fluctuation.}
          fluctuation_bandwidth_hz: {type: number, unit: Hz, exclusiveMinimum: 0, default: 0.5, description: Bandwidth of both fluctuations.}
          motor_speed_ratio: {type: number, unit: "1", exclusiveMinimum: 0, default: 1.0, description: Motor speed over input-shaft speed.}
          motor_order_amplitudes_m_s2: {type: array, unit: m s-2, items: {type: number, minimum: 0}, default: [0.3, 0.1], description: "Motor-shaft orders 1, 2, ... at the sensor."}
          line_frequency_hz: {type: number, unit: Hz, exclusiveMinimum: 0, default: 50.0, description: Mains frequency.}
          line_amplitudes_m_s2: {type: array, unit: m s-2, items: {type: number, minimum: 0}, default: [0.1, 0.05], description: "Mains harmonics 1, 2, ... at the sensor."}
          carrier_tacho: {type: boolean, unit: "-", default: false, description: Reference the record to a carrier tacho instead of the input-shaft one.}
          steps_per_sample: {type: integer, unit: "1", minimum: 2, default: 8, description: "Integration steps of the gearbox model per output sample (even)."}
          transient_s: {type: number, unit: s, minimum: 0, default: 0.05, description: Simulated time dropped before the record starts.}
      recordings:
        type: object
        unit: "-"
        default: {}
        description: Manifest of real recordings, one entry per condition (used when source = recordings).
        additionalProperties:
          type: object
          unit: "-"
          description: One recording.
          additionalProperties: false
          required: [path, channel]
          properties:
            path: {type: string, unit: "-", description: "File (CSV/TSV, NPY/NPZ, MAT, WAV, HDF5, netCDF, TDMS)."}
            channel: {type: string, unit: "-", description: Accelerometer channel.}
            fs_hz: {type: [number, "null"], unit: Hz, exclusiveMinimum: 0, default: null, description: Sampling rate when the file stores none (checked against the file's otherwise).}
            units: {type: string, unit: "-", default: "m s-2", description: Units after the sensitivity.}
            sensitivity: {type: number, unit: raw per SI unit, default: 1.0, description: "Sensor sensitivity (e.g. V per m/s^2)."}
            tacho_channel: {type: [string, "null"], unit: "-", default: null, description: Tacho channel; null uses nominal_speed_hz.}
            channel_axis: {type: [integer, "null"], unit: "-", enum: [0, 1, null], default: null, description: "For channels stored in a 2-D variable (NPZ, MAT, HDF5, netCDF): the axis that counts channels, 0 one channel per row, 1 one per column (MATLAB's samples x channels); with channel_index (and tacho_index). For NPY, 1 names the columns of the array '0', '1', ... instead of its rows. null: channels are 1-D."}
            channel_index: {type: [integer, "null"], unit: "1", minimum: 0, default: null, description: "The signal's row or column of the channel's 2-D variable (with channel_axis)."}
            tacho_index: {type: [integer, "null"], unit: "1", minimum: 0, default: null, description: "The tacho's row or column of tacho_channel's 2-D variable (with channel_axis); tacho_channel may name the same variable as channel."}
            pulses_per_rev: {type: number, unit: "1", exclusiveMinimum: 0, default: 1, description: "Tacho pulses per revolution of tacho_shaft."}
            tacho_shaft: {type: string, unit: "-", enum: [input, carrier], default: input, description: "The shaft the tacho is on: the input (sun) shaft or the carrier."}
            nominal_speed_hz: {type: [number, "null"], unit: Hz, exclusiveMinimum: 0, default: null, description: Carrier speed when there is no tacho.}
            sensor_angle_rad: {type: [number, "null"], unit: rad, default: null, description: "Carrier angle, counted from the speed reference's first pulse, at which planet 0 is beneath the sensor (planet separation); null estimates it from the envelope of the mesh band over the carrier revolution (the phase of its planet-pass order N, modulo 2 pi / N; the recording artefact's sensor_angle attribute says so)."}
            date: {type: [string, "null"], unit: "-", default: null, description: "When the recording was taken, ISO 8601 (2026-03-01 or 2026-03-01T14:30): the time axis of the trend (results/diagnosis/trend.{nc,md}), which needs one for every recording but the healthy ones."}
      data_folders:
        type: array
        unit: "-"
        items: {type: string, minLength: 1}
        minItems: 1
        description: "Folders the manifest's recordings may lie in (relative ones from the working directory, as the recordings' paths). Not set: the working directory the stages run in (the project folder under Snakemake), where relative paths start. Each recording's path is resolved, following symlinks and '..', and logged; one that lies outside every data folder gives a warning naming the entry: add its folder here to silence it."
      bandpass_low_hz: {type: number, unit: Hz, exclusiveMinimum: 0, default: 10.0, description: Band-pass lower edge (thesis 10 Hz).}
      bandpass_high_hz: {type: number, unit: Hz, exclusiveMinimum: 0, default: 10000.0, description: Band-pass upper edge (thesis 10 kHz).}
      bandpass_order: {type: integer, unit: "1", minimum: 1, maximum: 8, default: 1, description: "Butterworth order of each pass of the zero-phase band-pass (the thesis does not give it). 1 is 12 dB per octave at each edge, the slope of a single-pass second-order filter; at 4, the band-limited one-revolution TSA is so smooth that an AR(32) predicts even band-passed white noise to RSS/SSS 5.5e-5, below the thesis's 1e-3 whatever the data."}
      samples_per_rev: {type: integer, unit: "1", minimum: 64, default: 8192, description: TSA angle-grid points per carrier revolution.}
      angle_refinement: {type: string, unit: "-", enum: [auto, always, never], default: auto, description: "Refine the carrier angle by the phase of the strongest mesh line (computed order tracking seeded by the tacho or the nominal speed; a coarse tacho keeps its high orders): always, never, or auto (for recordings, not for the synthetic rigs, whose tacho is exact). The recording artefact says which line and how well (speed_refinement_* attributes); a record on which no line can be followed keeps its reference, with a warning."}
      max_speed_jump: {type: number, unit: "1", exclusiveMinimum: 0, default: 0.2, description: "Largest relative change between successive tacho pulse intervals; a larger jump is an error (a missed or extra pulse?)."}
      interpolation: {type: string, unit: "-", enum: [cubic, linear, bandlimited], default: cubic, description: "TSA interpolation between samples: cubic spline (under 1 % error to fs/5), linear, or bandlimited (4x windowed-sinc oversampling, then cubic: under 0.01 % to 0.4 fs)."}
      long_average_revs:
        type: [integer, "null"]
        unit: "1"
        minimum: 1
        default: null
        description: Revolutions of the second (long) average; null uses the planet-fault hunting period.
      sideband_harmonics: {type: integer, unit: "1", minimum: 1, default: 3, description: Mesh harmonics of the sideband table.}
      sideband_orders: {type: integer, unit: "1", minimum: 1, default: 12, description: "Carrier orders l either side of each mesh harmonic (lines k fm + l fc + p fs)."}
      sideband_sun_orders: {type: integer, unit: "1", minimum: 0, default: 1, description: "Sun-speed orders p of the sideband lines k fm + l fc + p fs."}
      reference_condition: {type: [string, "null"], unit: "-", default: null, description: "Condition the others are compared with in the sideband comparison (Figs 4.3-4.4); null takes the first of `conditions`."}
      reference_conditions: {type: [array, "null"], unit: "-", items: {type: string}, minItems: 1, uniqueItems: true, default: null, description: "The healthy conditions the calibrated detection is calibrated on (each a condition of `conditions`; several recordings of the healthy gearbox, or one long one, cut into segments of two hunting periods); null: the reference condition alone."}
      planet_window: {type: string, unit: "-", enum: [hann, tukey, rectangular], default: hann, description: "Window of McFadden's planet separation (Hann per McFadden 1994)."}
      planet_window_width_rev: {type: [number, "null"], unit: "1", exclusiveMinimum: 0, maximum: 1, default: null, description: "Planet-separation window width in carrier revolutions; null gives 1/N."}
      samples_per_tooth: {type: integer, unit: "1", minimum: 8, default: 64, description: Angle-grid points per tooth of the planet and sun averages.}
      cwt_wavelet: {type: string, unit: "-", enum: [bump, morlet, gmw], default: bump, description: CWT wavelet (thesis bump).}
      cwt_voices_per_octave: {type: integer, unit: "1", minimum: 4, default: 16, description: CWT voices per octave.}
  fstar:
    type: object
    unit: "-"
    description: "FS-TAR models of each condition's averages -> results/fstar/{condition}_{order_grid,model,psd}.nc (thesis chapters 5-7)."
    additionalProperties: false
    default: {}
    properties:
      na_range:
        type: array
        unit: "1"
        items: {type: integer, minimum: 1}
        minItems: 2
        maxItems: 2
        default: [2, 40]
        description: "AR orders of the BIC grid, [first, last] inclusive (thesis 2-40)."
      pa_range:
        type: array
        unit: "1"
        items: {type: integer, minimum: 1}
        minItems: 2
        maxItems: 2
        default: [1, 15]
        description: "AR basis sizes of the BIC grid, [first, last] inclusive (thesis 1-15)."
      ps_grid: {type: [integer, string], unit: "1", minimum: 1, pattern: "^pa$", default: pa, description: "Variance basis size of every grid model: an integer (1 is a constant variance), or pa for FS-TAR(na)[pa, pa], a variance basis of each model's AR basis size (the thesis's one functional subspace order)."}
      basis: {type: string, unit: "-", enum: [thesis, fourier, legendre, chebyshev], default: thesis, description: "Basis family: thesis eq 7.1 (half-period harmonics), periodic Fourier, Legendre or Chebyshev."}
      extended_basis: {type: integer, unit: "1", minimum: 2, default: 13, description: "Size of the extended AR and variance bases that APD refinement starts from (thesis 13)."}
      apd_threshold: {type: [number, "null"], unit: "1", exclusiveMinimum: 0, default: null, description: "Stop APD elimination before a removal above this APD; null walks the whole path and keeps the minimum-BIC structure."}
      apd_ar_deviation: {type: string, unit: "-", enum: [mean, sum], default: mean, description: "The AR part of APD: the mean of the na lags' relative deviations, on the variance part's scale, or their sum as eq 5.20 prints it (which drops the whole variance basis first at na = 32: E-TS-3)."}
      variance: {type: string, unit: "-", enum: [irls, ols], default: irls, description: Innovations-variance estimation (IRLS maximum likelihood after OLS, or OLS only).}
      psd_frequencies: {type: integer, unit: "1", minimum: 16, default: 1024, description: Frequencies of the model PSD map from 0 to fs/2.}
      psd_time_step: {type: integer, unit: "1", minimum: 1, default: 8, description: Samples between the stored times of the PSD map and the frozen modes.}
      n_harmonics: {type: integer, unit: "1", minimum: 1, default: 25, description: Mesh harmonics whose PSD is tracked over time.}
      long_average:
        type: boolean
        unit: "-"
        default: true
        description: "Also model the long (hunting-period) average, with the order found on the one-revolution grid and a Fourier basis at the carrier, planet-pass and planet-rotation harmonics of the long record."
  detection:
    type: object
    unit: "-"
    description: "Detection calibrated on the healthy recordings (measured.reference_conditions) -> results/diagnosis/{calibration,<condition>_detection,detection}.nc and detection.md: every statistic's null distribution from healthy segments, a p-value per statistic and a decision at the PFA, and 'none', 'undetermined' or the component."
    additionalProperties: false
    default: {}
    properties:
      enabled: {type: string, unit: "-", enum: [auto, always, never], default: auto, description: "Run it: always, never, or auto (for recordings, not for the synthetic rigs, whose records are too short to calibrate on)."}
      pfa: {type: number, unit: "1", exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.05, description: "False-alarm probability of every decision; the healthy data must hold at least 1/pfa - 1 + n_reference segments of two hunting periods (the calibration says how many more it needs)."}
      na: {type: integer, unit: "1", minimum: 1, default: 24, description: AR order of every segment's FS-TAR model.}
      n_reference: {type: integer, unit: "1", minimum: 1, default: 4, description: Healthy segments whose models are averaged into the reference; the others make the null distributions.}
      detector: {type: string, unit: "-", enum: [fstar_distance_peak, fstar_distance_mean, fstar_variance_ratio, rms, kurtosis, crest_factor, fm0, fm4, na4, m6a, m8a, er, witness_peak, low_order_rise, low_order_deviation, combined], default: combined, description: "The statistic whose decision is the detection: by default combined, the largest of the low-order deviation's and each localisation witness's scores beyond their own healthy nulls, which the blind trial found the better detector on both rigs (docs/user-guide.md); fstar_distance_peak is the thesis's."}
  detection_study:
    type: object
    unit: "-"
    description: "Detection study on the synthetic rig: FS-TAR statistics against classical indicators over severities x locations x seeds x SNR x speed fluctuation -> results/diagnosis/detection_study.{nc,md}. The gear set is measured.gearset."
    additionalProperties: false
    default: {}
    properties:
      enabled: {type: boolean, unit: "-", default: true, description: Run the study in make reproduce.}
      locations:
        type: array
        unit: "-"
        items: {type: string, enum: [planet, sun, ring]}
        minItems: 1
        uniqueItems: true
        default: [planet, sun, ring]
        description: Fault locations (a planet tooth of planet 0, a sun tooth, a ring tooth).
      severities:
        type: array
        unit: "1"
        items: {type: number, exclusiveMinimum: 0}
        minItems: 1
        default: [0.1, 0.25, 0.6, 1.2]
        description: "Impact amplitudes relative to the first mesh harmonic, increasing (the rig's mild pitting 0.25, severe pitting 0.6, chipped tooth 1.2)."
      seeds_per_cell: {type: integer, unit: "1", minimum: 2, default: 16, description: Faulty records per (location, severity, SNR, fluctuation) cell.}
      n_healthy: {type: integer, unit: "1", minimum: 2, default: 100, description: "Healthy records per (SNR, fluctuation) cell: the null distribution; a false-alarm probability p needs 1/p of them."}
      snr_db:
        type: array
        unit: dB
        items: {type: number}
        minItems: 1
        default: [20.0, 10.0]
        description: Signal-to-noise ratios (noise against the healthy gear-mesh signal).
      speed_fluctuation:
        type: array
        unit: "1"
        items: {type: number, minimum: 0, exclusiveMaximum: 0.5}
        minItems: 1
        default: [0.01, 0.05]
        description: Relative carrier-speed fluctuation amplitudes (0.5 Hz sinusoid).
      duration_s: {type: number, unit: s, exclusiveMinimum: 0, default: 8.2, description: "Record length; two hunting periods (48 carrier revolutions at 6 Hz) or more."}
      fs_hz: {type: number, unit: Hz, exclusiveMinimum: 0, default: 25600.0, description: "Sampling rate of the study's records (half the main rig's: the resonances stop at 6.5 kHz)."}
      bandpass_low_hz: {type: number, unit: Hz, exclusiveMinimum: 0, default: 10.0, description: Band-pass lower edge.}
      bandpass_high_hz: {type: number, unit: Hz, exclusiveMinimum: 0, default: 7000.0, description: "Band-pass upper edge; below the angle grid's Nyquist (samples_per_rev x carrier speed / 2)."}
      samples_per_rev: {type: integer, unit: "1", minimum: 64, default: 2560, description: Angle-grid points per carrier revolution of the averages.}
      long_average_revs: {type: [integer, "null"], unit: "1", minimum: 1, default: null, description: "Revolutions of the long TSA; null: the planet-fault hunting period (24 for 23/24/73)."}
      na: {type: integer, unit: "1", minimum: 1, default: 24, description: "AR order of every record's FS-TAR model (8 leaves no poles for the fault's resonances: AUC 0.4-0.6 at 10 dB and severity 0.25; 24 gives 0.94-0.98)."}
      n_reference: {type: integer, unit: "1", minimum: 1, default: 4, description: "Healthy records whose models are averaged into each cell's reference (its estimation noise falls as 1/sqrt(n))."}
      pfa: {type: number, unit: "1", exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.01, description: False-alarm probability at which thresholds are set on the healthy population.}
      n_bootstrap: {type: integer, unit: "1", minimum: 10, default: 1000, description: Bootstrap resamples of each AUC interval.}
      detector: {type: string, unit: "-", enum: [fstar_distance_peak, fstar_distance_mean, fstar_variance_ratio, rms, kurtosis, crest_factor, fm0, fm4, na4, m6a, m8a, er, witness_peak, low_order_rise], default: fstar_distance_peak, description: "The statistic whose calibrated threshold decides detection before localisation (the thesis reads the distance's peaks)."}
      moderate_severity: {type: number, unit: "1", minimum: 0, default: 0.25, description: "Severity from which the AUC goal (>= 0.95 for the FS-TAR distance) is checked."}
      severe_severity: {type: number, unit: "1", minimum: 0, default: 0.6, description: "Severity from which the localisation goal (>= 95 %) is checked (the rig's severe pitting)."}
      seed: {type: integer, unit: "1", minimum: 0, default: 20261215, description: Seed of every record (one SeedSequence per record; independent of the job split).}
      rig: {type: string, unit: "-", enum: [analytic, dynamic], default: analytic, description: "Synthetic rig that draws the study's records: the analytic rig (0.2 s a record at 25.6 kHz) or the dynamic one (about 2.5 s a record; its severities multiply the severe-pitting damage on the faulty member's tooth). The default grid of 1168 records takes 4 min on the analytic rig and about 50 min on the dynamic one, on two cores."}
      chunk_records: {type: integer, unit: "1", minimum: 1, default: 64, description: "Records per job (one cell and group per job, split further above this); more jobs run in parallel."}
      compare:
        type: [object, "null"]
        unit: "-"
        additionalProperties: false
        description: "A second study on another rig, its results beside this one's in detection_study.md (results/comparison/<rig>/diagnosis/): the keys given here replace this section's; null runs none. The default is the dynamic rig on a grid it can afford in make reproduce (1 cell, 20 healthy and 36 faulty records, about 2 s each)."
        default: {rig: dynamic, n_healthy: 20, pfa: 0.05, seeds_per_cell: 4, severities: [0.5, 1.0, 2.0], snr_db: [10.0], speed_fluctuation: [0.01], n_bootstrap: 200, moderate_severity: 1.0, severe_severity: 2.0, chunk_records: 12}
        properties:
          rig: {type: string, unit: "-", enum: [analytic, dynamic], description: The comparison study's rig.}
          n_healthy: {type: integer, unit: "1", minimum: 2, description: Healthy records per cell.}
          pfa: {type: number, unit: "1", exclusiveMinimum: 0, exclusiveMaximum: 1, description: False-alarm probability.}
          seeds_per_cell: {type: integer, unit: "1", minimum: 2, description: Faulty records per (location, severity, cell).}
          severities: {type: array, unit: "1", items: {type: number, exclusiveMinimum: 0}, minItems: 1, description: "Severities, increasing (on the dynamic rig, multiples of the severe pitting)."}
          locations: {type: array, unit: "-", items: {type: string, enum: [planet, sun, ring]}, minItems: 1, uniqueItems: true, description: Fault locations.}
          snr_db: {type: array, unit: dB, items: {type: number}, minItems: 1, description: Signal-to-noise ratios.}
          speed_fluctuation: {type: array, unit: "1", items: {type: number, minimum: 0, exclusiveMaximum: 0.5}, minItems: 1, description: Speed fluctuations.}
          n_bootstrap: {type: integer, unit: "1", minimum: 10, description: Bootstrap resamples of each AUC interval.}
          moderate_severity: {type: number, unit: "1", minimum: 0, description: Severity from which the AUC goal is checked.}
          severe_severity: {type: number, unit: "1", minimum: 0, description: Severity from which the localisation goal is checked.}
          chunk_records: {type: integer, unit: "1", minimum: 1, description: Records per job.}
          seed: {type: integer, unit: "1", minimum: 0, description: Seed of every record.}
  blind_trial:
    type: object
    unit: "-"
    description: "Blind trial of the calibrated detection (detection section) on the synthetic rigs -> results/diagnosis/blind_trial.{nc,md}: each rig's gearbox hides its sensor angle, every record starts at a random carrier angle and mean speed; every rig's baseline calibrates, every rig's records are assessed (same-rig and transfer pairs). Processing as detection_study (sampling rate, band-pass, angle grid), model as detection (AR order, detector). Not in make reproduce unless enabled: make blind-trial runs it (one job of about 9 min with both rigs on a 2-core Zen 5; 16 min on an older EPYC with 13 baseline recordings)."
    additionalProperties: false
    default: {}
    properties:
      enabled: {type: boolean, unit: "-", default: false, description: "Run it in make reproduce (make blind-trial runs it either way)."}
      rigs:
        type: array
        unit: "-"
        items: {type: string, enum: [analytic, dynamic]}
        minItems: 1
        uniqueItems: true
        default: [analytic, dynamic]
        description: The rigs; each calibrates the chain on its baseline and draws later records, and every pair is scored.
      locations: {type: array, unit: "-", items: {type: string, enum: [planet, sun, ring]}, minItems: 1, uniqueItems: true, default: [planet, sun, ring], description: Fault locations.}
      severities: {type: array, unit: "1", items: {type: number, exclusiveMinimum: 0}, minItems: 1, default: [0.25, 0.6], description: "Severities on each rig's own scale (analytic: impact over the first mesh harmonic; dynamic: multiples of the severe pitting)."}
      seeds_per_severity: {type: integer, unit: "1", minimum: 2, default: 8, description: Faulty later records per location and severity.}
      n_healthy: {type: integer, unit: "1", minimum: 2, default: 20, description: "Healthy later records: the measured false-alarm rate's denominator and the AUC's healthy side."}
      baseline_segments: {type: integer, unit: "1", minimum: 2, default: 43, description: "Segments of two hunting periods in the baseline; at least n_reference + 1/pfa - 1, and n_reference + 2/pfa - 1 for thresholds that no single healthy segment sets (the largest null value is the threshold below that)."}
      baseline_records: {type: integer, unit: "1", minimum: 1, default: 43, description: "Healthy recordings the baseline comes from: 1 is one long recording cut into segments; more are separate recordings, each with its own start and speed (a baseline from one recording understates the spread between recordings: on the dynamic rig 13 of 20 healthy later records were then called faulty at PFA 0.1)."}
      n_reference: {type: integer, unit: "1", minimum: 1, default: 3, description: Baseline segments averaged into the reference; the others make the null.}
      pfa: {type: number, unit: "1", exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.1, description: False-alarm probability of every decision.}
      snr_db: {type: number, unit: dB, default: 10.0, description: Signal-to-noise ratio of every record.}
      speed_fluctuation: {type: number, unit: "1", minimum: 0, exclusiveMaximum: 0.5, default: 0.01, description: Slow random speed fluctuation within a record, a fraction of the speed.}
      speed_spread: {type: number, unit: "1", minimum: 0, exclusiveMaximum: 0.2, default: 0.005, description: "Each record's mean speed is drawn uniformly within this fraction of measured.carrier_speed_hz (a speed-controlled drive at one set point)."}
      n_bootstrap: {type: integer, unit: "1", minimum: 10, default: 1000, description: Bootstrap resamples of each AUC interval.}
      seed: {type: integer, unit: "1", minimum: 0, default: 20261224, description: Root of every draw (sensor angles, mesh phases, crops, speeds, noise).}
  recordings:
    type: object
    unit: "-"
    description: "Rerun recordings (results/recordings/{case}.rrd) of every simulation and recording condition: a side channel that reads the artefacts and never feeds them."
    additionalProperties: false
    default: {}
    properties:
      enabled: {type: boolean, unit: "-", default: true, description: Write the recordings in make reproduce.}
      max_raw_samples: {type: integer, unit: "1", minimum: 1024, default: 1048576, description: "Raw records longer than this are decimated (every k-th sample) in the recording only; the artefacts keep every sample."}
  figures:
    type: object
    unit: "-"
    description: Figure output.
    additionalProperties: false
    default: {}
    properties:
      dpi: {type: integer, unit: "1/inch", minimum: 30, maximum: 600, default: 120, description: Raster resolution.}
      format: {type: string, unit: "-", enum: [png, svg, pdf], default: png, description: File format.}
