<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="CableRobotPlant" instantiationToken="{40ff8b07-97e1-3dfc-a4e3-10c03ae1ddb6}" description="Planar cable robot (trolley, two winches, platform) as an index-3 DAE in redundant coordinates, integrated through Maggi&apos;s formulation with a QR decomposition of the constraint Jacobian; cable tensions from the reaction forces; noisy encoders, force sensors and IMU." version="0.1.0" license="MIT OR Apache-2.0" generationTool="mbs-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="CableRobotPlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false" maxOutputDerivativeOrder="0"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232" offset="0.0"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232" offset="0.0"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="rad/s (deg/s)" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="rad (deg)" unit="rad" displayUnit="deg"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="N.m.s/rad" unit="N.m.s/rad"/>
    <Float64Type name="J" unit="J"/>
    <Float64Type name="1/s" unit="1/s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard"/>
    <Category name="logStatusError" description="Messages with status fmi3Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal"/>
    <Category name="logCalls" description="Every call of an FMI function, with its arguments"/>
    <Category name="logAll" description="All messages"/>
    <Category name="logSlack" description="A cable tension below tension_min: when it starts and when it ends"/>
    <Category name="logDrives" description="An input saturated to its drive&apos;s limit: when it starts and when it ends"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="u_s" valueReference="1" description="Trolley setpoint velocity" causality="input" variability="continuous" declaredType="m/s" start="0.0"/>
    <Float64 name="u_l1" valueReference="2" description="Setpoint velocity of winch 1 (left cable)" causality="input" variability="continuous" declaredType="m/s" start="0.0"/>
    <Float64 name="u_l2" valueReference="3" description="Setpoint velocity of winch 2 (right cable)" causality="input" variability="continuous" declaredType="m/s" start="0.0"/>
    <Float64 name="s_meas" valueReference="4" description="Trolley encoder, with noise" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="l1_meas" valueReference="5" description="Winch 1 encoder (cable length), with noise" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="l2_meas" valueReference="6" description="Winch 2 encoder (cable length), with noise" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="F1_meas" valueReference="7" description="Force sensor of cable 1, with noise" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="F2_meas" valueReference="8" description="Force sensor of cable 2, with noise" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="acc_x_meas" valueReference="9" description="IMU specific force along the platform, with noise" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="acc_z_meas" valueReference="10" description="IMU specific force normal to the platform (up), with noise" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="omega_meas" valueReference="11" description="IMU rate (gyro), with noise" causality="output" variability="continuous" initial="calculated" declaredType="rad/s (deg/s)"/>
    <Float64 name="phi" valueReference="12" description="Sway angle: trolley midpoint to attachment midpoint, from the vertical, positive towards +x" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="acc_x" valueReference="13" description="Exact IMU specific force along the platform" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="acc_z" valueReference="14" description="Exact IMU specific force normal to the platform (up)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="m_p" valueReference="15" description="Platform mass" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0.1" max="10000.0" start="18.9"/>
    <Float64 name="I_p" valueReference="16" description="Platform inertia about its centre of gravity" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.001" max="10000.0" start="2.5"/>
    <Float64 name="m_s" valueReference="17" description="Trolley equivalent mass (reflected inertia of motor and gearbox)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="1.0" max="100000.0" start="1000.0"/>
    <Float64 name="m_w" valueReference="18" description="Equivalent mass of one winch at its cable" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="1.0" max="100000.0" start="1000.0"/>
    <Float64 name="k_s" valueReference="19" description="Trolley velocity-loop gain" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="1.0" max="1000000.0" start="20000.0"/>
    <Float64 name="k_w" valueReference="20" description="Winch velocity-loop gain" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="1.0" max="1000000.0" start="20000.0"/>
    <Float64 name="a" valueReference="21" description="Half spacing of the cable exits on the trolley" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.01" max="10.0" start="0.5"/>
    <Float64 name="b" valueReference="22" description="Half spacing of the attachment points on the platform" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.01" max="10.0" start="0.5"/>
    <Float64 name="h" valueReference="23" description="Height of the attachment points above the platform&apos;s centre of gravity" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.0" max="10.0" start="0.18"/>
    <Float64 name="g" valueReference="24" description="Gravity (acts in +z, z points down)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="1.0" max="100.0" start="9.81"/>
    <Float64 name="d_x" valueReference="25" description="Viscous damping of the platform in x" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0.0" max="100000.0" start="0.0"/>
    <Float64 name="d_z" valueReference="26" description="Viscous damping of the platform in z" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0.0" max="100000.0" start="0.0"/>
    <Float64 name="d_delta" valueReference="27" description="Viscous damping of the platform rotation" causality="parameter" variability="fixed" initial="exact" declaredType="N.m.s/rad" min="0.0" max="100000.0" start="0.0"/>
    <Float64 name="s_start" valueReference="28" description="Initial trolley position" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-1000.0" max="1000.0" start="16.0"/>
    <Float64 name="x_p_start" valueReference="29" description="Initial platform x (centre of gravity)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-1000.0" max="1000.0" start="16.0"/>
    <Float64 name="z_p_start" valueReference="30" description="Initial platform z (centre of gravity, z down)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-1000.0" max="1000.0" start="5.53"/>
    <Float64 name="delta_p_start" valueReference="31" description="Initial platform rotation" causality="parameter" variability="fixed" initial="exact" declaredType="rad (deg)" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    <Float64 name="v_s_start" valueReference="32" description="Initial trolley velocity" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="v_x_p_start" valueReference="33" description="Initial platform velocity in x" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="v_z_p_start" valueReference="34" description="Initial platform velocity in z" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="omega_p_start" valueReference="35" description="Initial platform rotation rate" causality="parameter" variability="fixed" initial="exact" declaredType="rad/s (deg/s)" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="sigma_encoder" valueReference="36" description="Standard deviation of the trolley and winch encoders (plant sensor noise)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.0" max="1.0" start="0.0001"/>
    <Float64 name="sigma_force" valueReference="37" description="Standard deviation of the cable force sensors (plant sensor noise)" causality="parameter" variability="fixed" initial="exact" declaredType="N" min="0.0" max="10000.0" start="0.5"/>
    <Float64 name="sigma_acc" valueReference="38" description="Standard deviation of the IMU specific force (plant sensor noise)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0.0" max="100.0" start="0.02"/>
    <Float64 name="sigma_gyro" valueReference="39" description="Standard deviation of the IMU rate (plant sensor noise)" causality="parameter" variability="fixed" initial="exact" declaredType="rad/s (deg/s)" min="0.0" max="10.0" start="0.002"/>
    <UInt64 name="noise_seed" valueReference="40" description="Seed of the sensor noise: the same seed gives the same run" causality="parameter" variability="fixed" initial="exact" min="0" max="4294967295" start="1"/>
    <Float64 name="sensor_period" valueReference="41" description="Sample period of the sensors: the noise is drawn once per sample (from noise_seed and the sample&apos;s index) and held until the next, whatever the communication step" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0.0001" max="1.0" start="0.01"/>
    <Float64 name="s" valueReference="42" description="Trolley position" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="l1" valueReference="43" description="Free length of cable 1" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="l2" valueReference="44" description="Free length of cable 2" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="x_p" valueReference="45" description="Platform centre of gravity, x" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="z_p" valueReference="46" description="Platform centre of gravity, z (down)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="delta_p" valueReference="47" description="Platform rotation" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="v_s" valueReference="48" description="Trolley velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_l1" valueReference="49" description="Rate of cable length 1" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_l2" valueReference="50" description="Rate of cable length 2" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_x_p" valueReference="51" description="Platform velocity, x" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_z_p" valueReference="52" description="Platform velocity, z" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="omega_p" valueReference="53" description="Platform rotation rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s (deg/s)"/>
    <Float64 name="F1" valueReference="54" description="Tension of cable 1 (paper Eq. 19)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="F2" valueReference="55" description="Tension of cable 2 (paper Eq. 19)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="constraint_residual" valueReference="56" description="Largest |c_i(y)| of the constraints" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="velocity_residual" valueReference="57" description="Largest |(C y&apos;)_i| of the constraints on velocity level" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="energy" valueReference="58" description="Kinetic plus potential energy (drive masses included)" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="drive_work" valueReference="59" description="Work done by the drives since the start" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="tension_min" valueReference="60" description="Below this tension a cable counts as slack" causality="parameter" variability="fixed" initial="exact" declaredType="N" min="0.0" max="1000000.0" start="1.0"/>
    <Boolean name="cable_slack" valueReference="61" description="A tension fell below tension_min: the model is no longer valid" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="rel_tol" valueReference="62" description="Relative tolerance of the Dormand-Prince 5(4) integrator" causality="parameter" variability="fixed" initial="exact" min="1e-12" max="0.1" start="1e-10"/>
    <Float64 name="abs_tol" valueReference="63" description="Absolute tolerance of the integrator" causality="parameter" variability="fixed" initial="exact" min="1e-14" max="1.0" start="1e-12"/>
    <Float64 name="max_step" valueReference="64" description="Largest internal integration step" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0.0001" max="1.0" start="0.01"/>
    <Float64 name="baumgarte_alpha" valueReference="65" description="Baumgarte stabilisation rate of the constraints (0: off; end-of-step projection is always on)" causality="parameter" variability="fixed" initial="exact" declaredType="1/s" min="0.0" max="1000.0" start="0.0"/>
    <Float64 name="u_s_drive_max" valueReference="66" description="Largest magnitude of u_s the drive follows; a larger input is saturated to it" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="0.001" max="1000.0" start="10.0"/>
    <Float64 name="u_l1_drive_max" valueReference="67" description="Largest magnitude of u_l1 the drive follows; a larger input is saturated to it" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="0.001" max="1000.0" start="5.0"/>
    <Float64 name="u_l2_drive_max" valueReference="68" description="Largest magnitude of u_l2 the drive follows; a larger input is saturated to it" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="0.001" max="1000.0" start="5.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies="1 2 3"/>
    <Output valueReference="8" dependencies="1 2 3"/>
    <Output valueReference="9" dependencies="1 2 3"/>
    <Output valueReference="10" dependencies="1 2 3"/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies="1 2 3"/>
    <Output valueReference="14" dependencies="1 2 3"/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies=""/>
    <Output valueReference="44" dependencies=""/>
    <Output valueReference="45" dependencies=""/>
    <Output valueReference="46" dependencies=""/>
    <Output valueReference="47" dependencies=""/>
    <Output valueReference="48" dependencies=""/>
    <Output valueReference="49" dependencies=""/>
    <Output valueReference="50" dependencies=""/>
    <Output valueReference="51" dependencies=""/>
    <Output valueReference="52" dependencies=""/>
    <Output valueReference="53" dependencies=""/>
    <Output valueReference="54" dependencies="1 2 3"/>
    <Output valueReference="55" dependencies="1 2 3"/>
    <Output valueReference="56" dependencies=""/>
    <Output valueReference="57" dependencies=""/>
    <Output valueReference="58" dependencies=""/>
    <Output valueReference="59" dependencies=""/>
    <Output valueReference="61" dependencies=""/>
    <InitialUnknown valueReference="4" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="5" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="6" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="7" dependencies="1 2 3 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="8" dependencies="1 2 3 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="9" dependencies="1 2 3 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="10" dependencies="1 2 3 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="11" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="12" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="13" dependencies="1 2 3 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="14" dependencies="1 2 3 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="42" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="43" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="44" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="45" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="46" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="47" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="48" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="49" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="50" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="51" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="52" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="53" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="54" dependencies="1 2 3 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="55" dependencies="1 2 3 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="56" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="57" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="58" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="59" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    <InitialUnknown valueReference="61" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
  </ModelStructure>
</fmiModelDescription>
