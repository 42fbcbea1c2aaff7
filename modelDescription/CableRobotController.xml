<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CableRobotController" guid="{0ffd9d2f-73cc-a771-4130-2fa4fa28ee64}" description="Two-degree-of-freedom controller of the planar cable robot: servo-constraint feedforward, LQR on the Maggi/QR projection (LTI, LTV, or designed online at every sample), descriptor LQR after Bender and Laub, ODE LQR in minimal coordinates, and the DAE unscented Kalman filter that uses the cable-force measurements. Samples at t = k Ts, zero-order hold, no direct feedthrough." version="0.1.0" license="MIT OR Apache-2.0" generationTool="mbs-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="CableRobotController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false" maxOutputDerivativeOrder="0"/>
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
    <Category name="logReadings" description="Readings refused as implausible or surprising, or left out as outliers: when it starts and when it ends"/>
    <Category name="logObserver" description="Observer start, restarts and losses, and while the estimate is not valid"/>
    <Category name="logLimits" description="Commands clipped to u_s_max or u_l_max: when it starts and when it ends"/>
    <Category name="logTiming" description="Communication steps that are neither multiples nor divisors of Ts"/>
    <Category name="logDesign" description="The design at run time: the online design (controller = 5) failing at a sample (when it starts and when it ends); with reference_source = 1 the reference&apos;s start, each move to a new target, refused targets and what the inverse model meets on a move"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="s_meas" valueReference="0" description="Sensor signal s_meas of the plant" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="l1_meas" valueReference="1" description="Sensor signal l1_meas of the plant" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="l2_meas" valueReference="2" description="Sensor signal l2_meas of the plant" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="F1_meas" valueReference="3" description="Sensor signal F1_meas of the plant" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="F2_meas" valueReference="4" description="Sensor signal F2_meas of the plant" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="acc_x_meas" valueReference="5" description="Sensor signal acc_x_meas of the plant" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="acc_z_meas" valueReference="6" description="Sensor signal acc_z_meas of the plant" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="omega_meas" valueReference="7" description="Sensor signal omega_meas of the plant" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="u_s_manual" valueReference="8" description="Command u_s applied while the controller is not active" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="u_l1_manual" valueReference="9" description="Command u_l1 applied while the controller is not active" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="u_l2_manual" valueReference="10" description="Command u_l2 applied while the controller is not active" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="enable" valueReference="0" description="The controller may act (with t &gt;= t_on); otherwise the manual inputs are applied" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="u_s" valueReference="11" description="Command u_s actually sent (held between samples, within its limit)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="u_l1" valueReference="12" description="Command u_l1 actually sent (held between samples, within its limit)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="u_l2" valueReference="13" description="Command u_l2 actually sent (held between samples, within its limit)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="u_s_ff" valueReference="14" description="Feedforward part u_d of u_s (servo-constraint inverse model)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="u_l1_ff" valueReference="15" description="Feedforward part u_d of u_l1 (servo-constraint inverse model)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="u_l2_ff" valueReference="16" description="Feedforward part u_d of u_l2 (servo-constraint inverse model)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="s_est" valueReference="17" description="Estimated trolley position (0 until the observer has started)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="l1_est" valueReference="18" description="Estimated free length of cable 1 (0 until the observer has started)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="l2_est" valueReference="19" description="Estimated free length of cable 2 (0 until the observer has started)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="x_p_est" valueReference="20" description="Estimated platform centre of gravity, x (0 until the observer has started)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="z_p_est" valueReference="21" description="Estimated platform centre of gravity, z (down) (0 until the observer has started)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="delta_p_est" valueReference="22" description="Estimated platform rotation (0 until the observer has started)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="v_s_est" valueReference="23" description="Estimated trolley velocity (0 until the observer has started)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="v_l1_est" valueReference="24" description="Estimated rate of cable length 1 (0 until the observer has started)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="v_l2_est" valueReference="25" description="Estimated rate of cable length 2 (0 until the observer has started)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="v_x_p_est" valueReference="26" description="Estimated platform velocity, x (0 until the observer has started)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="v_z_p_est" valueReference="27" description="Estimated platform velocity, z (0 until the observer has started)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="omega_p_est" valueReference="28" description="Estimated platform rotation rate (0 until the observer has started)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="F1_est" valueReference="29" description="Estimated tension of cable 1 (Eq. 19)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="F2_est" valueReference="30" description="Estimated tension of cable 2 (Eq. 19)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="phi_est" valueReference="31" description="Estimated sway angle" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="s_d" valueReference="32" description="Desired trolley position (inverse model)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="l1_d" valueReference="33" description="Desired free length of cable 1 (inverse model)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="l2_d" valueReference="34" description="Desired free length of cable 2 (inverse model)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="x_p_d" valueReference="35" description="Desired platform centre of gravity, x (inverse model)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="z_p_d" valueReference="36" description="Desired platform centre of gravity, z (down) (inverse model)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="delta_p_d" valueReference="37" description="Desired platform rotation (inverse model)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="v_s_d" valueReference="38" description="Desired trolley velocity (inverse model)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="v_l1_d" valueReference="39" description="Desired rate of cable length 1 (inverse model)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="v_l2_d" valueReference="40" description="Desired rate of cable length 2 (inverse model)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="v_x_p_d" valueReference="41" description="Desired platform velocity, x (inverse model)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="v_z_p_d" valueReference="42" description="Desired platform velocity, z (inverse model)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="omega_p_d" valueReference="43" description="Desired platform rotation rate (inverse model)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="active" valueReference="1" description="The controller, not the manual input, set the current command" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="estimate_valid" valueReference="2" description="The estimate can be acted on: the observer has settled on plausible readings; while false an active controller commands 0 (drives hold)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="saturated" valueReference="3" description="A component of the command was clipped to u_s_max or u_l_max" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="Ts" valueReference="44" description="Sample time; samples at t = k Ts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="1.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="t_on" valueReference="45" description="The controller is active when enable is true and t &gt;= t_on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="x_p_d_start" valueReference="46" description="Reference start: platform x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="16.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="z_p_d_start" valueReference="47" description="Reference start: platform z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="5.53"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="delta_p_d_start" valueReference="48" description="Reference start: platform rotation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="x_p_d_end" valueReference="49" description="Reference end: platform x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="16.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="z_p_d_end" valueReference="50" description="Reference end: platform z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="5.53"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="delta_p_d_end" valueReference="51" description="Reference end: platform rotation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="t_ref_start" valueReference="52" description="Start of the rest-to-rest motion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="t_ref_duration" valueReference="53" description="Duration of the degree-9 rest-to-rest law; 0: constant reference at the end values" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="ltv_horizon" valueReference="54" description="controller = 2 (maggi_ltv): the differential Riccati equation is solved backwards from here (at least the end of the motion); the gain is held after it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="10000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="Q_LQR[1]" valueReference="55" description="Diagonal state weight on [y, y&apos;] of the chosen variant (the first 2 len(y) are used; controller 4 (ode_minimal_lti): [s, l, phi, s&apos;, l&apos;, phi&apos;])" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="Q_LQR[2]" valueReference="56" description="Diagonal state weight on [y, y&apos;] of the chosen variant (the first 2 len(y) are used; controller 4 (ode_minimal_lti): [s, l, phi, s&apos;, l&apos;, phi&apos;])" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="Q_LQR[3]" valueReference="57" description="Diagonal state weight on [y, y&apos;] of the chosen variant (the first 2 len(y) are used; controller 4 (ode_minimal_lti): [s, l, phi, s&apos;, l&apos;, phi&apos;])" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="Q_LQR[4]" valueReference="58" description="Diagonal state weight on [y, y&apos;] of the chosen variant (the first 2 len(y) are used; controller 4 (ode_minimal_lti): [s, l, phi, s&apos;, l&apos;, phi&apos;])" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1000000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="Q_LQR[5]" valueReference="59" description="Diagonal state weight on [y, y&apos;] of the chosen variant (the first 2 len(y) are used; controller 4 (ode_minimal_lti): [s, l, phi, s&apos;, l&apos;, phi&apos;])" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1000000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="Q_LQR[6]" valueReference="60" description="Diagonal state weight on [y, y&apos;] of the chosen variant (the first 2 len(y) are used; controller 4 (ode_minimal_lti): [s, l, phi, s&apos;, l&apos;, phi&apos;])" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1000000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="Q_LQR[7]" valueReference="61" description="Diagonal state weight on [y, y&apos;] of the chosen variant (the first 2 len(y) are used; controller 4 (ode_minimal_lti): [s, l, phi, s&apos;, l&apos;, phi&apos;])" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="Q_LQR[8]" valueReference="62" description="Diagonal state weight on [y, y&apos;] of the chosen variant (the first 2 len(y) are used; controller 4 (ode_minimal_lti): [s, l, phi, s&apos;, l&apos;, phi&apos;])" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="Q_LQR[9]" valueReference="63" description="Diagonal state weight on [y, y&apos;] of the chosen variant (the first 2 len(y) are used; controller 4 (ode_minimal_lti): [s, l, phi, s&apos;, l&apos;, phi&apos;])" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="Q_LQR[10]" valueReference="64" description="Diagonal state weight on [y, y&apos;] of the chosen variant (the first 2 len(y) are used; controller 4 (ode_minimal_lti): [s, l, phi, s&apos;, l&apos;, phi&apos;])" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="Q_LQR[11]" valueReference="65" description="Diagonal state weight on [y, y&apos;] of the chosen variant (the first 2 len(y) are used; controller 4 (ode_minimal_lti): [s, l, phi, s&apos;, l&apos;, phi&apos;])" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="Q_LQR[12]" valueReference="66" description="Diagonal state weight on [y, y&apos;] of the chosen variant (the first 2 len(y) are used; controller 4 (ode_minimal_lti): [s, l, phi, s&apos;, l&apos;, phi&apos;])" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="R_LQR[1]" valueReference="67" description="Diagonal input weight (the first len(u) are used)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="R_LQR[2]" valueReference="68" description="Diagonal input weight (the first len(u) are used)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="R_LQR[3]" valueReference="69" description="Diagonal input weight (the first len(u) are used)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="process_noise" valueReference="70" description="UKF process noise: spectral density of white acceleration noise per tangent coordinate (m2/s3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-8" max="100.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="ukf_alpha" valueReference="71" description="Unscented transform: sigma-point spread alpha" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.01" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="ukf_beta" valueReference="72" description="Unscented transform: beta (2 for Gaussian)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="10.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="ukf_kappa" valueReference="73" description="Unscented transform: secondary scaling kappa" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="init_sigma_position" valueReference="74" description="Initial standard deviation of the estimate, tangent positions" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="10.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="init_sigma_velocity" valueReference="75" description="Initial standard deviation of the estimate, tangent velocities (the observer starts at rest)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-6" max="10.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="u_s_max" valueReference="76" description="Largest trolley command; every command is clipped to it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.001" max="100.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="u_l_max" valueReference="77" description="Largest winch command; every command is clipped to it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.001" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="sigma_encoder" valueReference="78" description="Standard deviation of the trolley and winch encoders (measurement noise model of the observer)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="sigma_force" valueReference="79" description="Standard deviation of the cable force sensors (measurement noise model of the observer)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="10000.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="sigma_acc" valueReference="80" description="Standard deviation of the IMU specific force (measurement noise model of the observer)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" max="100.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="sigma_gyro" valueReference="81" description="Standard deviation of the IMU rate (measurement noise model of the observer)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" max="10.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="m_p" valueReference="82" description="Platform mass (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.1" max="10000.0" start="18.9"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="I_p" valueReference="83" description="Platform inertia about its centre of gravity (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.001" max="10000.0" start="2.5"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="m_s" valueReference="84" description="Trolley equivalent mass (reflected inertia of motor and gearbox) (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="100000.0" start="1000.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="m_w" valueReference="85" description="Equivalent mass of one winch at its cable (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="100000.0" start="1000.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="k_s" valueReference="86" description="Trolley velocity-loop gain (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="1.0" max="1000000.0" start="20000.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="k_w" valueReference="87" description="Winch velocity-loop gain (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="1.0" max="1000000.0" start="20000.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="a" valueReference="88" description="Half spacing of the cable exits on the trolley (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="10.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="b" valueReference="89" description="Half spacing of the attachment points on the platform (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="10.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="h" valueReference="90" description="Height of the attachment points above the platform&apos;s centre of gravity (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="10.0" start="0.18"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="g" valueReference="91" description="Gravity (acts in +z, z points down) (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="1.0" max="100.0" start="9.81"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="d_x" valueReference="92" description="Viscous damping of the platform in x (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="d_z" valueReference="93" description="Viscous damping of the platform in z (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="d_delta" valueReference="94" description="Viscous damping of the platform rotation (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="s_start" valueReference="95" description="Initial trolley position (used only when init_from_readings is false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="16.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="x_p_start" valueReference="96" description="Initial platform x (centre of gravity) (used only when init_from_readings is false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="16.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="z_p_start" valueReference="97" description="Initial platform z (centre of gravity, z down) (used only when init_from_readings is false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000.0" max="1000.0" start="5.53"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="delta_p_start" valueReference="98" description="Initial platform rotation (used only when init_from_readings is false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="v_s_start" valueReference="99" description="Initial trolley velocity (used only when init_from_readings is false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="v_x_p_start" valueReference="100" description="Initial platform velocity in x (used only when init_from_readings is false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="v_z_p_start" valueReference="101" description="Initial platform velocity in z (used only when init_from_readings is false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="omega_p_start" valueReference="102" description="Initial platform rotation rate (used only when init_from_readings is false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="controller" valueReference="0" description="The feedback: 0 (feedforward_only) feedforward only; 1 (maggi_lti) Maggi/QR LQR, LTI; 2 (maggi_ltv) Maggi/QR LQR, LTV; 3 (descriptor_lti) descriptor LQR (Bender and Laub), LTI; 4 (ode_minimal_lti) ODE LQR in minimal coordinates (synchronous cables only); 5 (maggi_online) Maggi/QR LQR designed online at every sample" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="5" start="1"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="model_variant" valueReference="1" description="The design model: 0 (full) full; 1 (fixed_trolley) fixed trolley; 2 (synchronous_cables) synchronous cables" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="ukf_substeps" valueReference="2" description="RK4 steps of the UKF prediction per sample" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="1"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="hold_at_on" valueReference="4" description="Latch the estimated position at t_on as a constant reference (platform at rest below the trolley)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="use_force_sensors" valueReference="5" description="The observer uses the cable force measurements (algebraic variables)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="init_from_readings" valueReference="6" description="The observer starts from the state the first plausible readings imply (platform at rest below the measured cables); false: from the *_start parameters" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="reference_source" valueReference="3" description="0 (parameters) parameters: one move from *_d_start to *_d_end; 1 (inputs) inputs: the reference starts where the first estimate puts the platform, and each new target (x_p_target, z_p_target, delta_p_target) starts a move of t_ref_duration from the current desired output" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="command_delay" valueReference="4" description="Communication steps until a command reaches the plant, for the observer&apos;s prediction: 0 the master passes each command on before the plant steps (controller first, then plant: Gauss-Seidel; the project&apos;s own master); 1 it steps both with the values of the last exchange (Jacobi: SSP readers, libcosim, Ecos, OMSimulator, FMU containers in parallel mode)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="x_p_target" valueReference="103" description="Target platform x (reference_source = 1): a new value starts a move to it; a target the robot cannot hold is refused with a warning" causality="input" variability="continuous">
      <Real unit="m" start="16.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="z_p_target" valueReference="104" description="Target platform z (reference_source = 1): a new value starts a move to it; a target the robot cannot hold is refused with a warning" causality="input" variability="continuous">
      <Real unit="m" start="5.53"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="delta_p_target" valueReference="105" description="Target platform rotation (reference_source = 1): a new value starts a move to it; a target the robot cannot hold is refused with a warning" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="moving" valueReference="7" description="A move of the reference is under way" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="119" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="13" dependencies="9 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="14" dependencies="10 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="15" dependencies="11 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="16" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="17" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="18" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="19" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="20" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="21" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="22" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="23" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="24" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="25" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="26" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="27" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="28" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="29" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="30" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="31" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="32" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="33" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="34" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="35" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="36" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="37" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="38" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="39" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="40" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="41" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="42" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="43" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="44" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="45" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="46" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="47" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="48" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
      <Unknown index="119" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
