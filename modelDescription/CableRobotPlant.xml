<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CableRobotPlant" guid="{bcda6453-83e8-7df8-d55d-54b93537e8d6}" description="Planar cable robot (trolley, two winches, platform) as an index-3 DAE in redundant coordinates, integrated through Maggi&apos;s formulation with a QR decomposition of the constraint Jacobian; cable tensions from the reaction forces; noisy encoders, force sensors and IMU." version="0.1.0" license="MIT OR Apache-2.0" generationTool="mbs-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="CableRobotPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false" maxOutputDerivativeOrder="0"/>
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
  <LogCategories>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal"/>
    <Category name="logCalls" description="Every call of an FMI function, with its arguments"/>
    <Category name="logAll" description="All messages"/>
    <Category name="logSlack" description="A cable tension below tension_min: when it starts and when it ends"/>
    <Category name="logDrives" description="An input saturated to its drive&apos;s limit: when it starts and when it ends"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="u_s" valueReference="0" description="Trolley setpoint velocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="u_l1" valueReference="1" description="Setpoint velocity of winch 1 (left cable)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="u_l2" valueReference="2" description="Setpoint velocity of winch 2 (right cable)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="s_meas" valueReference="3" description="Trolley encoder, with noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="l1_meas" valueReference="4" description="Winch 1 encoder (cable length), with noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="l2_meas" valueReference="5" description="Winch 2 encoder (cable length), with noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="F1_meas" valueReference="6" description="Force sensor of cable 1, with noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="F2_meas" valueReference="7" description="Force sensor of cable 2, with noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="acc_x_meas" valueReference="8" description="IMU specific force along the platform, with noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="acc_z_meas" valueReference="9" description="IMU specific force normal to the platform (up), with noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="omega_meas" valueReference="10" description="IMU rate (gyro), with noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="phi" valueReference="11" description="Sway angle: trolley midpoint to attachment midpoint, from the vertical, positive towards +x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="acc_x" valueReference="12" description="Exact IMU specific force along the platform" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="acc_z" valueReference="13" description="Exact IMU specific force normal to the platform (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="m_p" valueReference="14" description="Platform mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.1" max="10000.0" start="18.9"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="I_p" valueReference="15" description="Platform inertia about its centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.001" max="10000.0" start="2.5"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="m_s" valueReference="16" description="Trolley equivalent mass (reflected inertia of motor and gearbox)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="100000.0" start="1000.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="m_w" valueReference="17" description="Equivalent mass of one winch at its cable" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="100000.0" start="1000.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="k_s" valueReference="18" description="Trolley velocity-loop gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="1.0" max="1000000.0" start="20000.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="k_w" valueReference="19" description="Winch velocity-loop gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="1.0" max="1000000.0" start="20000.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="a" valueReference="20" description="Half spacing of the cable exits on the trolley" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="10.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="b" valueReference="21" description="Half spacing of the attachment points on the platform" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="10.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="h" valueReference="22" description="Height of the attachment points above the platform&apos;s centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="10.0" start="0.18"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="g" valueReference="23" description="Gravity (acts in +z, z points down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="1.0" max="100.0" start="9.81"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="d_x" valueReference="24" description="Viscous damping of the platform in x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="d_z" valueReference="25" description="Viscous damping of the platform in z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="d_delta" valueReference="26" description="Viscous damping of the platform rotation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="s_start" valueReference="27" description="Initial trolley position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="16.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="x_p_start" valueReference="28" description="Initial platform x (centre of gravity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="16.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="z_p_start" valueReference="29" description="Initial platform z (centre of gravity, z down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="5.53"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="delta_p_start" valueReference="30" description="Initial platform rotation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="v_s_start" valueReference="31" description="Initial trolley velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="v_x_p_start" valueReference="32" description="Initial platform velocity in x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="v_z_p_start" valueReference="33" description="Initial platform velocity in z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="omega_p_start" valueReference="34" description="Initial platform rotation rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="sigma_encoder" valueReference="35" description="Standard deviation of the trolley and winch encoders (plant sensor noise)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="sigma_force" valueReference="36" description="Standard deviation of the cable force sensors (plant sensor noise)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="10000.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="sigma_acc" valueReference="37" description="Standard deviation of the IMU specific force (plant sensor noise)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" max="100.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="sigma_gyro" valueReference="38" description="Standard deviation of the IMU rate (plant sensor noise)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" max="10.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="noise_seed" valueReference="0" description="Seed of the sensor noise: the same seed gives the same run" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="sensor_period" valueReference="39" description="Sample period of the sensors: the noise is drawn once per sample (from noise_seed and the sample&apos;s index) and held until the next, whatever the communication step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="1.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="s" valueReference="40" description="Trolley position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="l1" valueReference="41" description="Free length of cable 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="l2" valueReference="42" description="Free length of cable 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="x_p" valueReference="43" description="Platform centre of gravity, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="z_p" valueReference="44" description="Platform centre of gravity, z (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="delta_p" valueReference="45" description="Platform rotation" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="v_s" valueReference="46" description="Trolley velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="v_l1" valueReference="47" description="Rate of cable length 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="v_l2" valueReference="48" description="Rate of cable length 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="v_x_p" valueReference="49" description="Platform velocity, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="v_z_p" valueReference="50" description="Platform velocity, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="omega_p" valueReference="51" description="Platform rotation rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="F1" valueReference="52" description="Tension of cable 1 (paper Eq. 19)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="F2" valueReference="53" description="Tension of cable 2 (paper Eq. 19)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="constraint_residual" valueReference="54" description="Largest |c_i(y)| of the constraints" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="velocity_residual" valueReference="55" description="Largest |(C y&apos;)_i| of the constraints on velocity level" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="energy" valueReference="56" description="Kinetic plus potential energy (drive masses included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="drive_work" valueReference="57" description="Work done by the drives since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="tension_min" valueReference="58" description="Below this tension a cable counts as slack" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="cable_slack" valueReference="0" description="A tension fell below tension_min: the model is no longer valid" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="rel_tol" valueReference="59" description="Relative tolerance of the Dormand-Prince 5(4) integrator" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-12" max="0.1" start="1e-10"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="abs_tol" valueReference="60" description="Absolute tolerance of the integrator" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-14" max="1.0" start="1e-12"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="max_step" valueReference="61" description="Largest internal integration step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="1.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="baumgarte_alpha" valueReference="62" description="Baumgarte stabilisation rate of the constraints (0: off; end-of-step projection is always on)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="u_s_drive_max" valueReference="63" description="Largest magnitude of u_s the drive follows; a larger input is saturated to it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.001" max="1000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="u_l1_drive_max" valueReference="64" description="Largest magnitude of u_l1 the drive follows; a larger input is saturated to it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.001" max="1000.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="u_l2_drive_max" valueReference="65" description="Largest magnitude of u_l2 the drive follows; a larger input is saturated to it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.001" max="1000.0" start="5.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies="1 2 3"/>
      <Unknown index="8" dependencies="1 2 3"/>
      <Unknown index="9" dependencies="1 2 3"/>
      <Unknown index="10" dependencies="1 2 3"/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies="1 2 3"/>
      <Unknown index="14" dependencies="1 2 3"/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies="1 2 3"/>
      <Unknown index="55" dependencies="1 2 3"/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="61" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="5" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="6" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="7" dependencies="1 2 3 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="8" dependencies="1 2 3 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="9" dependencies="1 2 3 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="10" dependencies="1 2 3 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="11" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="12" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="13" dependencies="1 2 3 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="14" dependencies="1 2 3 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="42" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="43" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="44" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="45" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="46" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="47" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="48" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="49" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="50" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="51" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="52" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="53" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="54" dependencies="1 2 3 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="55" dependencies="1 2 3 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="56" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="57" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="58" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="59" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
      <Unknown index="61" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 62 63 64 65 66 67 68"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
