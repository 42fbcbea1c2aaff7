<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="OverheadCrane" instantiationToken="{e93512d9-f2bf-5191-b550-b8d07931ecd6}" description="Overhead crane (Otto and Seifried 2018): trolley on a rail, point load on a cable of fixed length, in redundant coordinates [x_c, x_l, z_l] with one constraint; Maggi&apos;s formulation with a QR decomposition of the constraint Jacobian." version="0.1.0" license="MIT OR Apache-2.0" generationTool="mbs-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="OverheadCrane" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false" maxOutputDerivativeOrder="0"/>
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
    <Float64Type name="N" unit="N"/>
    <Float64Type name="rad (deg)" unit="rad" displayUnit="deg"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="rad/s (deg/s)" unit="rad/s" displayUnit="deg/s"/>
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
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="F" valueReference="1" description="Force on the trolley" causality="input" variability="continuous" declaredType="N" start="0.0"/>
    <Float64 name="phi" valueReference="2" description="Swing angle from the vertical, positive towards +x" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="m_c" valueReference="3" description="Trolley mass" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0.1" max="10000.0" start="10.0"/>
    <Float64 name="m_l" valueReference="4" description="Load mass" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0.01" max="10000.0" start="5.0"/>
    <Float64 name="L" valueReference="5" description="Cable length" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.1" max="100.0" start="2.0"/>
    <Float64 name="d_c" valueReference="6" description="Viscous friction of the trolley" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0.0" max="10000.0" start="0.0"/>
    <Float64 name="g" valueReference="7" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="1.0" max="100.0" start="9.81"/>
    <Float64 name="x_c_start" valueReference="8" description="Initial trolley position" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="v_c_start" valueReference="9" description="Initial trolley velocity" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="phi_start" valueReference="10" description="Initial swing angle" causality="parameter" variability="fixed" initial="exact" declaredType="rad (deg)" min="-1.5" max="1.5" start="0.05"/>
    <Float64 name="phi_dot_start" valueReference="11" description="Initial swing rate" causality="parameter" variability="fixed" initial="exact" declaredType="rad/s (deg/s)" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="x_c" valueReference="12" description="Trolley position" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="x_l" valueReference="13" description="Load position, x" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="z_l" valueReference="14" description="Load position, z (down)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="v_c" valueReference="15" description="Trolley velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_x_l" valueReference="16" description="Load velocity, x" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_z_l" valueReference="17" description="Load velocity, z" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="T" valueReference="18" description="Cable tension" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="constraint_residual" valueReference="19" description="Largest |c_i(y)| of the constraints" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="velocity_residual" valueReference="20" description="Largest |(C y&apos;)_i| of the constraints on velocity level" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="energy" valueReference="21" description="Kinetic plus potential energy (drive masses included)" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="drive_work" valueReference="22" description="Work done by the drives since the start" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="tension_min" valueReference="23" description="Below this tension a cable counts as slack" causality="parameter" variability="fixed" initial="exact" declaredType="N" min="0.0" max="1000000.0" start="1.0"/>
    <Boolean name="cable_slack" valueReference="24" description="A tension fell below tension_min: the model is no longer valid" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="rel_tol" valueReference="25" description="Relative tolerance of the Dormand-Prince 5(4) integrator" causality="parameter" variability="fixed" initial="exact" min="1e-12" max="0.1" start="1e-10"/>
    <Float64 name="abs_tol" valueReference="26" description="Absolute tolerance of the integrator" causality="parameter" variability="fixed" initial="exact" min="1e-14" max="1.0" start="1e-12"/>
    <Float64 name="max_step" valueReference="27" description="Largest internal integration step" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0.0001" max="1.0" start="0.01"/>
    <Float64 name="baumgarte_alpha" valueReference="28" description="Baumgarte stabilisation rate of the constraints (0: off; end-of-step projection is always on)" causality="parameter" variability="fixed" initial="exact" declaredType="1/s" min="0.0" max="1000.0" start="0.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies="1"/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <InitialUnknown valueReference="2" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
    <InitialUnknown valueReference="12" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
    <InitialUnknown valueReference="13" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
    <InitialUnknown valueReference="14" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
    <InitialUnknown valueReference="15" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
    <InitialUnknown valueReference="16" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
    <InitialUnknown valueReference="17" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
    <InitialUnknown valueReference="18" dependencies="1 3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
    <InitialUnknown valueReference="19" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
    <InitialUnknown valueReference="20" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
    <InitialUnknown valueReference="21" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
    <InitialUnknown valueReference="22" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
    <InitialUnknown valueReference="24" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
  </ModelStructure>
</fmiModelDescription>
