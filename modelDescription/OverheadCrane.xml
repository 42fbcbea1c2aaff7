<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="OverheadCrane" guid="{279497ce-d152-f618-67ff-301ab47a43b2}" description="Overhead crane (Otto and Seifried 2018): trolley on a rail, point load on a cable of fixed length, in redundant coordinates [x_c, x_l, z_l] with one constraint; Maggi&apos;s formulation with a QR decomposition of the constraint Jacobian." version="0.1.0" license="MIT OR Apache-2.0" generationTool="mbs-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="OverheadCrane" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false" maxOutputDerivativeOrder="0"/>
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
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="F" valueReference="0" description="Force on the trolley" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="phi" valueReference="1" description="Swing angle from the vertical, positive towards +x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="m_c" valueReference="2" description="Trolley mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.1" max="10000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="m_l" valueReference="3" description="Load mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.01" max="10000.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="L" valueReference="4" description="Cable length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="100.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="d_c" valueReference="5" description="Viscous friction of the trolley" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="g" valueReference="6" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="1.0" max="100.0" start="9.81"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="x_c_start" valueReference="7" description="Initial trolley position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="v_c_start" valueReference="8" description="Initial trolley velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="phi_start" valueReference="9" description="Initial swing angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5" max="1.5" start="0.05"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="phi_dot_start" valueReference="10" description="Initial swing rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="x_c" valueReference="11" description="Trolley position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="x_l" valueReference="12" description="Load position, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="z_l" valueReference="13" description="Load position, z (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="v_c" valueReference="14" description="Trolley velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="v_x_l" valueReference="15" description="Load velocity, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="v_z_l" valueReference="16" description="Load velocity, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="T" valueReference="17" description="Cable tension" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="constraint_residual" valueReference="18" description="Largest |c_i(y)| of the constraints" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="velocity_residual" valueReference="19" description="Largest |(C y&apos;)_i| of the constraints on velocity level" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="energy" valueReference="20" description="Kinetic plus potential energy (drive masses included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="drive_work" valueReference="21" description="Work done by the drives since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="tension_min" valueReference="22" description="Below this tension a cable counts as slack" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="cable_slack" valueReference="0" description="A tension fell below tension_min: the model is no longer valid" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="rel_tol" valueReference="23" description="Relative tolerance of the Dormand-Prince 5(4) integrator" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-12" max="0.1" start="1e-10"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="abs_tol" valueReference="24" description="Absolute tolerance of the integrator" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-14" max="1.0" start="1e-12"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="max_step" valueReference="25" description="Largest internal integration step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="1.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="baumgarte_alpha" valueReference="26" description="Baumgarte stabilisation rate of the constraints (0: off; end-of-step projection is always on)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies="1"/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="24" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
      <Unknown index="12" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
      <Unknown index="13" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
      <Unknown index="14" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
      <Unknown index="15" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
      <Unknown index="16" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
      <Unknown index="17" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
      <Unknown index="18" dependencies="1 3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
      <Unknown index="19" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
      <Unknown index="20" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
      <Unknown index="21" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
      <Unknown index="22" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
      <Unknown index="24" dependencies="3 4 5 6 7 8 9 10 11 23 25 26 27 28"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
