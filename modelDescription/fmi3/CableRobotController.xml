<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="CableRobotController" instantiationToken="{3f7f3fb2-cc47-ea58-cfee-64065c4bd6a4}" description="Two-degree-of-freedom controller of the planar cable robot: servo-constraint feedforward, LQR on the Maggi/QR projection (LTI, LTV, or designed online at every sample), descriptor LQR after Bender and Laub, ODE LQR in minimal coordinates, and the DAE unscented Kalman filter that uses the cable-force measurements. Samples at t = k Ts, zero-order hold, no direct feedthrough." version="0.1.0" license="MIT OR Apache-2.0" generationTool="mbs-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="CableRobotController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false" maxOutputDerivativeOrder="0"/>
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
    <Float64Type name="m" unit="m"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="rad/s (deg/s)" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="rad (deg)" unit="rad" displayUnit="deg"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="N.m.s/rad" unit="N.m.s/rad"/>
    <EnumerationType name="Controller" description="The feedback of the two-degree-of-freedom controller">
      <Item name="feedforward_only" value="0" description="Servo-constraint feedforward u_d alone"/>
      <Item name="maggi_lti" value="1" description="Feedforward plus LQR on the Maggi/QR projection, LTI at the final reference point"/>
      <Item name="maggi_ltv" value="2" description="Feedforward plus LQR on the Maggi/QR projection, LTV along the reference (differential Riccati)"/>
      <Item name="descriptor_lti" value="3" description="Feedforward plus descriptor LQR (Bender and Laub 1987), LTI"/>
      <Item name="ode_minimal_lti" value="4" description="Feedforward plus LQR on the minimal-coordinate ODE model (synchronous cables only), LTI"/>
      <Item name="maggi_online" value="5" description="Feedforward plus LQR on the Maggi/QR projection, designed online at every sample&apos;s desired state (CARE warm-started from the previous sample)"/>
    </EnumerationType>
    <EnumerationType name="ModelVariant" description="The model the controller is designed on">
      <Item name="full" value="0" description="Full model y = [s, l1, l2, x_p, z_p, delta_p], inputs [u_s, u_l1, u_l2]"/>
      <Item name="fixed_trolley" value="1" description="Trolley held (u_s = 0): y = [l1, l2, x_p, z_p, delta_p], inputs [u_l1, u_l2]"/>
      <Item name="synchronous_cables" value="2" description="Both cables driven together: y = [s, l, x_p, z_p], inputs [u_s, u_l]"/>
    </EnumerationType>
    <EnumerationType name="ReferenceSource" description="Where the controller&apos;s reference comes from">
      <Item name="parameters" value="0" description="One move from *_d_start to *_d_end, fixed by the parameters"/>
      <Item name="inputs" value="1" description="Targets from the inputs x_p_target, z_p_target, delta_p_target at run time; each new target starts a move of t_ref_duration from the current desired output"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard"/>
    <Category name="logStatusError" description="Messages with status fmi3Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal"/>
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
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="s_meas" valueReference="1" description="Sensor signal s_meas of the plant" causality="input" variability="continuous" declaredType="m" start="0.0"/>
    <Float64 name="l1_meas" valueReference="2" description="Sensor signal l1_meas of the plant" causality="input" variability="continuous" declaredType="m" start="0.0"/>
    <Float64 name="l2_meas" valueReference="3" description="Sensor signal l2_meas of the plant" causality="input" variability="continuous" declaredType="m" start="0.0"/>
    <Float64 name="F1_meas" valueReference="4" description="Sensor signal F1_meas of the plant" causality="input" variability="continuous" declaredType="N" start="0.0"/>
    <Float64 name="F2_meas" valueReference="5" description="Sensor signal F2_meas of the plant" causality="input" variability="continuous" declaredType="N" start="0.0"/>
    <Float64 name="acc_x_meas" valueReference="6" description="Sensor signal acc_x_meas of the plant" causality="input" variability="continuous" declaredType="m/s2" start="0.0"/>
    <Float64 name="acc_z_meas" valueReference="7" description="Sensor signal acc_z_meas of the plant" causality="input" variability="continuous" declaredType="m/s2" start="0.0"/>
    <Float64 name="omega_meas" valueReference="8" description="Sensor signal omega_meas of the plant" causality="input" variability="continuous" declaredType="rad/s (deg/s)" start="0.0"/>
    <Float64 name="u_s_manual" valueReference="9" description="Command u_s applied while the controller is not active" causality="input" variability="continuous" declaredType="m/s" start="0.0"/>
    <Float64 name="u_l1_manual" valueReference="10" description="Command u_l1 applied while the controller is not active" causality="input" variability="continuous" declaredType="m/s" start="0.0"/>
    <Float64 name="u_l2_manual" valueReference="11" description="Command u_l2 applied while the controller is not active" causality="input" variability="continuous" declaredType="m/s" start="0.0"/>
    <Boolean name="enable" valueReference="12" description="The controller may act (with t &gt;= t_on); otherwise the manual inputs are applied" causality="input" variability="discrete" start="true"/>
    <Float64 name="u_s" valueReference="13" description="Command u_s actually sent (held between samples, within its limit)" causality="output" variability="discrete" initial="calculated" declaredType="m/s"/>
    <Float64 name="u_l1" valueReference="14" description="Command u_l1 actually sent (held between samples, within its limit)" causality="output" variability="discrete" initial="calculated" declaredType="m/s"/>
    <Float64 name="u_l2" valueReference="15" description="Command u_l2 actually sent (held between samples, within its limit)" causality="output" variability="discrete" initial="calculated" declaredType="m/s"/>
    <Float64 name="u_s_ff" valueReference="16" description="Feedforward part u_d of u_s (servo-constraint inverse model)" causality="output" variability="discrete" initial="calculated" declaredType="m/s"/>
    <Float64 name="u_l1_ff" valueReference="17" description="Feedforward part u_d of u_l1 (servo-constraint inverse model)" causality="output" variability="discrete" initial="calculated" declaredType="m/s"/>
    <Float64 name="u_l2_ff" valueReference="18" description="Feedforward part u_d of u_l2 (servo-constraint inverse model)" causality="output" variability="discrete" initial="calculated" declaredType="m/s"/>
    <Float64 name="s_est" valueReference="19" description="Estimated trolley position (0 until the observer has started)" causality="output" variability="discrete" initial="calculated" declaredType="m"/>
    <Float64 name="l1_est" valueReference="20" description="Estimated free length of cable 1 (0 until the observer has started)" causality="output" variability="discrete" initial="calculated" declaredType="m"/>
    <Float64 name="l2_est" valueReference="21" description="Estimated free length of cable 2 (0 until the observer has started)" causality="output" variability="discrete" initial="calculated" declaredType="m"/>
    <Float64 name="x_p_est" valueReference="22" description="Estimated platform centre of gravity, x (0 until the observer has started)" causality="output" variability="discrete" initial="calculated" declaredType="m"/>
    <Float64 name="z_p_est" valueReference="23" description="Estimated platform centre of gravity, z (down) (0 until the observer has started)" causality="output" variability="discrete" initial="calculated" declaredType="m"/>
    <Float64 name="delta_p_est" valueReference="24" description="Estimated platform rotation (0 until the observer has started)" causality="output" variability="discrete" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="v_s_est" valueReference="25" description="Estimated trolley velocity (0 until the observer has started)" causality="output" variability="discrete" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_l1_est" valueReference="26" description="Estimated rate of cable length 1 (0 until the observer has started)" causality="output" variability="discrete" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_l2_est" valueReference="27" description="Estimated rate of cable length 2 (0 until the observer has started)" causality="output" variability="discrete" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_x_p_est" valueReference="28" description="Estimated platform velocity, x (0 until the observer has started)" causality="output" variability="discrete" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_z_p_est" valueReference="29" description="Estimated platform velocity, z (0 until the observer has started)" causality="output" variability="discrete" initial="calculated" declaredType="m/s"/>
    <Float64 name="omega_p_est" valueReference="30" description="Estimated platform rotation rate (0 until the observer has started)" causality="output" variability="discrete" initial="calculated" declaredType="rad/s (deg/s)"/>
    <Float64 name="F1_est" valueReference="31" description="Estimated tension of cable 1 (Eq. 19)" causality="output" variability="discrete" initial="calculated" declaredType="N"/>
    <Float64 name="F2_est" valueReference="32" description="Estimated tension of cable 2 (Eq. 19)" causality="output" variability="discrete" initial="calculated" declaredType="N"/>
    <Float64 name="phi_est" valueReference="33" description="Estimated sway angle" causality="output" variability="discrete" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="s_d" valueReference="34" description="Desired trolley position (inverse model)" causality="output" variability="discrete" initial="calculated" declaredType="m"/>
    <Float64 name="l1_d" valueReference="35" description="Desired free length of cable 1 (inverse model)" causality="output" variability="discrete" initial="calculated" declaredType="m"/>
    <Float64 name="l2_d" valueReference="36" description="Desired free length of cable 2 (inverse model)" causality="output" variability="discrete" initial="calculated" declaredType="m"/>
    <Float64 name="x_p_d" valueReference="37" description="Desired platform centre of gravity, x (inverse model)" causality="output" variability="discrete" initial="calculated" declaredType="m"/>
    <Float64 name="z_p_d" valueReference="38" description="Desired platform centre of gravity, z (down) (inverse model)" causality="output" variability="discrete" initial="calculated" declaredType="m"/>
    <Float64 name="delta_p_d" valueReference="39" description="Desired platform rotation (inverse model)" causality="output" variability="discrete" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="v_s_d" valueReference="40" description="Desired trolley velocity (inverse model)" causality="output" variability="discrete" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_l1_d" valueReference="41" description="Desired rate of cable length 1 (inverse model)" causality="output" variability="discrete" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_l2_d" valueReference="42" description="Desired rate of cable length 2 (inverse model)" causality="output" variability="discrete" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_x_p_d" valueReference="43" description="Desired platform velocity, x (inverse model)" causality="output" variability="discrete" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_z_p_d" valueReference="44" description="Desired platform velocity, z (inverse model)" causality="output" variability="discrete" initial="calculated" declaredType="m/s"/>
    <Float64 name="omega_p_d" valueReference="45" description="Desired platform rotation rate (inverse model)" causality="output" variability="discrete" initial="calculated" declaredType="rad/s (deg/s)"/>
    <Boolean name="active" valueReference="46" description="The controller, not the manual input, set the current command" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="estimate_valid" valueReference="47" description="The estimate can be acted on: the observer has settled on plausible readings; while false an active controller commands 0 (drives hold)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="saturated" valueReference="48" description="A component of the command was clipped to u_s_max or u_l_max" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="Ts" valueReference="49" description="Sample time; samples at t = k Ts" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0.0001" max="1.0" start="0.01"/>
    <Float64 name="t_on" valueReference="50" description="The controller is active when enable is true and t &gt;= t_on" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="x_p_d_start" valueReference="51" description="Reference start: platform x" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-1000.0" max="1000.0" start="16.0"/>
    <Float64 name="z_p_d_start" valueReference="52" description="Reference start: platform z" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-1000.0" max="1000.0" start="5.53"/>
    <Float64 name="delta_p_d_start" valueReference="53" description="Reference start: platform rotation" causality="parameter" variability="fixed" initial="exact" declaredType="rad (deg)" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    <Float64 name="x_p_d_end" valueReference="54" description="Reference end: platform x" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-1000.0" max="1000.0" start="16.0"/>
    <Float64 name="z_p_d_end" valueReference="55" description="Reference end: platform z" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-1000.0" max="1000.0" start="5.53"/>
    <Float64 name="delta_p_d_end" valueReference="56" description="Reference end: platform rotation" causality="parameter" variability="fixed" initial="exact" declaredType="rad (deg)" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    <Float64 name="t_ref_start" valueReference="57" description="Start of the rest-to-rest motion" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="-10000.0" max="10000.0" start="0.0"/>
    <Float64 name="t_ref_duration" valueReference="58" description="Duration of the degree-9 rest-to-rest law; 0: constant reference at the end values" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0.0" max="10000.0" start="0.0"/>
    <Float64 name="ltv_horizon" valueReference="59" description="controller = 2 (maggi_ltv): the differential Riccati equation is solved backwards from here (at least the end of the motion); the gain is held after it" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0.0" max="10000.0" start="20.0"/>
    <Float64 name="Q_LQR" valueReference="60" description="Diagonal state weight on [y, y&apos;] of the chosen variant (the first 2 len(y) are used; controller 4 (ode_minimal_lti): [s, l, phi, s&apos;, l&apos;, phi&apos;])" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1000000.0" start="1.0 1.0 1.0 10.0 10.0 10.0 0.1 0.1 0.1 1.0 1.0 1.0">
      <Dimension start="12"/>
    </Float64>
    <Float64 name="R_LQR" valueReference="61" description="Diagonal input weight (the first len(u) are used)" causality="parameter" variability="fixed" initial="exact" min="1e-6" max="1000000.0" start="1.0 1.0 1.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="process_noise" valueReference="62" description="UKF process noise: spectral density of white acceleration noise per tangent coordinate (m2/s3)" causality="parameter" variability="fixed" initial="exact" min="1e-8" max="100.0" start="0.001"/>
    <Float64 name="ukf_alpha" valueReference="63" description="Unscented transform: sigma-point spread alpha" causality="parameter" variability="fixed" initial="exact" min="0.01" max="2.0" start="1.0"/>
    <Float64 name="ukf_beta" valueReference="64" description="Unscented transform: beta (2 for Gaussian)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="10.0" start="2.0"/>
    <Float64 name="ukf_kappa" valueReference="65" description="Unscented transform: secondary scaling kappa" causality="parameter" variability="fixed" initial="exact" min="0.0" max="10.0" start="0.0"/>
    <Float64 name="init_sigma_position" valueReference="66" description="Initial standard deviation of the estimate, tangent positions" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="1e-6" max="10.0" start="0.1"/>
    <Float64 name="init_sigma_velocity" valueReference="67" description="Initial standard deviation of the estimate, tangent velocities (the observer starts at rest)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="1e-6" max="10.0" start="0.1"/>
    <Float64 name="u_s_max" valueReference="68" description="Largest trolley command; every command is clipped to it" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="0.001" max="100.0" start="2.0"/>
    <Float64 name="u_l_max" valueReference="69" description="Largest winch command; every command is clipped to it" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="0.001" max="100.0" start="1.0"/>
    <Float64 name="sigma_encoder" valueReference="70" description="Standard deviation of the trolley and winch encoders (measurement noise model of the observer)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.0" max="1.0" start="0.0001"/>
    <Float64 name="sigma_force" valueReference="71" description="Standard deviation of the cable force sensors (measurement noise model of the observer)" causality="parameter" variability="fixed" initial="exact" declaredType="N" min="0.0" max="10000.0" start="0.5"/>
    <Float64 name="sigma_acc" valueReference="72" description="Standard deviation of the IMU specific force (measurement noise model of the observer)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0.0" max="100.0" start="0.02"/>
    <Float64 name="sigma_gyro" valueReference="73" description="Standard deviation of the IMU rate (measurement noise model of the observer)" causality="parameter" variability="fixed" initial="exact" declaredType="rad/s (deg/s)" min="0.0" max="10.0" start="0.002"/>
    <Float64 name="m_p" valueReference="74" description="Platform mass (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0.1" max="10000.0" start="18.9"/>
    <Float64 name="I_p" valueReference="75" description="Platform inertia about its centre of gravity (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.001" max="10000.0" start="2.5"/>
    <Float64 name="m_s" valueReference="76" description="Trolley equivalent mass (reflected inertia of motor and gearbox) (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="1.0" max="100000.0" start="1000.0"/>
    <Float64 name="m_w" valueReference="77" description="Equivalent mass of one winch at its cable (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="1.0" max="100000.0" start="1000.0"/>
    <Float64 name="k_s" valueReference="78" description="Trolley velocity-loop gain (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="1.0" max="1000000.0" start="20000.0"/>
    <Float64 name="k_w" valueReference="79" description="Winch velocity-loop gain (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="1.0" max="1000000.0" start="20000.0"/>
    <Float64 name="a" valueReference="80" description="Half spacing of the cable exits on the trolley (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.01" max="10.0" start="0.5"/>
    <Float64 name="b" valueReference="81" description="Half spacing of the attachment points on the platform (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.01" max="10.0" start="0.5"/>
    <Float64 name="h" valueReference="82" description="Height of the attachment points above the platform&apos;s centre of gravity (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.0" max="10.0" start="0.18"/>
    <Float64 name="g" valueReference="83" description="Gravity (acts in +z, z points down) (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="1.0" max="100.0" start="9.81"/>
    <Float64 name="d_x" valueReference="84" description="Viscous damping of the platform in x (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0.0" max="100000.0" start="0.0"/>
    <Float64 name="d_z" valueReference="85" description="Viscous damping of the platform in z (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0.0" max="100000.0" start="0.0"/>
    <Float64 name="d_delta" valueReference="86" description="Viscous damping of the platform rotation (the controller&apos;s model)" causality="parameter" variability="fixed" initial="exact" declaredType="N.m.s/rad" min="0.0" max="100000.0" start="0.0"/>
    <Float64 name="s_start" valueReference="87" description="Initial trolley position (used only when init_from_readings is false)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-1000.0" max="1000.0" start="16.0"/>
    <Float64 name="x_p_start" valueReference="88" description="Initial platform x (centre of gravity) (used only when init_from_readings is false)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-1000.0" max="1000.0" start="16.0"/>
    <Float64 name="z_p_start" valueReference="89" description="Initial platform z (centre of gravity, z down) (used only when init_from_readings is false)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="-1000.0" max="1000.0" start="5.53"/>
    <Float64 name="delta_p_start" valueReference="90" description="Initial platform rotation (used only when init_from_readings is false)" causality="parameter" variability="fixed" initial="exact" declaredType="rad (deg)" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    <Float64 name="v_s_start" valueReference="91" description="Initial trolley velocity (used only when init_from_readings is false)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="v_x_p_start" valueReference="92" description="Initial platform velocity in x (used only when init_from_readings is false)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="v_z_p_start" valueReference="93" description="Initial platform velocity in z (used only when init_from_readings is false)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="omega_p_start" valueReference="94" description="Initial platform rotation rate (used only when init_from_readings is false)" causality="parameter" variability="fixed" initial="exact" declaredType="rad/s (deg/s)" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="controller" valueReference="95" description="The feedback: 0 (feedforward_only) feedforward only; 1 (maggi_lti) Maggi/QR LQR, LTI; 2 (maggi_ltv) Maggi/QR LQR, LTV; 3 (descriptor_lti) descriptor LQR (Bender and Laub), LTI; 4 (ode_minimal_lti) ODE LQR in minimal coordinates (synchronous cables only); 5 (maggi_online) Maggi/QR LQR designed online at every sample" causality="parameter" variability="fixed" initial="exact" declaredType="Controller" start="1"/>
    <Enumeration name="model_variant" valueReference="96" description="The design model: 0 (full) full; 1 (fixed_trolley) fixed trolley; 2 (synchronous_cables) synchronous cables" causality="parameter" variability="fixed" initial="exact" declaredType="ModelVariant" start="0"/>
    <Int32 name="ukf_substeps" valueReference="97" description="RK4 steps of the UKF prediction per sample" causality="parameter" variability="fixed" initial="exact" min="1" max="100" start="1"/>
    <Boolean name="hold_at_on" valueReference="98" description="Latch the estimated position at t_on as a constant reference (platform at rest below the trolley)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="use_force_sensors" valueReference="99" description="The observer uses the cable force measurements (algebraic variables)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="init_from_readings" valueReference="100" description="The observer starts from the state the first plausible readings imply (platform at rest below the measured cables); false: from the *_start parameters" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Enumeration name="reference_source" valueReference="101" description="0 (parameters) parameters: one move from *_d_start to *_d_end; 1 (inputs) inputs: the reference starts where the first estimate puts the platform, and each new target (x_p_target, z_p_target, delta_p_target) starts a move of t_ref_duration from the current desired output" causality="parameter" variability="fixed" initial="exact" declaredType="ReferenceSource" start="0"/>
    <Int32 name="command_delay" valueReference="102" description="Communication steps until a command reaches the plant, for the observer&apos;s prediction: 0 the master passes each command on before the plant steps (controller first, then plant: Gauss-Seidel; the project&apos;s own master); 1 it steps both with the values of the last exchange (Jacobi: SSP readers, libcosim, Ecos, OMSimulator, FMU containers in parallel mode)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Float64 name="x_p_target" valueReference="103" description="Target platform x (reference_source = 1): a new value starts a move to it; a target the robot cannot hold is refused with a warning" causality="input" variability="continuous" declaredType="m" start="16.0"/>
    <Float64 name="z_p_target" valueReference="104" description="Target platform z (reference_source = 1): a new value starts a move to it; a target the robot cannot hold is refused with a warning" causality="input" variability="continuous" declaredType="m" start="5.53"/>
    <Float64 name="delta_p_target" valueReference="105" description="Target platform rotation (reference_source = 1): a new value starts a move to it; a target the robot cannot hold is refused with a warning" causality="input" variability="continuous" declaredType="rad (deg)" start="0.0"/>
    <Boolean name="moving" valueReference="106" description="A move of the reference is under way" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="39" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies=""/>
    <Output valueReference="44" dependencies=""/>
    <Output valueReference="45" dependencies=""/>
    <Output valueReference="46" dependencies=""/>
    <Output valueReference="47" dependencies=""/>
    <Output valueReference="48" dependencies=""/>
    <Output valueReference="106" dependencies=""/>
    <InitialUnknown valueReference="13" dependencies="9 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="14" dependencies="10 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="15" dependencies="11 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="16" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="17" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="18" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="19" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="20" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="21" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="22" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="23" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="24" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="25" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="26" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="27" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="28" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="29" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="30" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="31" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="32" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="33" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="34" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="35" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="36" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="37" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="38" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="39" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="40" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="41" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="42" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="43" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="44" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="45" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="46" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="47" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="48" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
    <InitialUnknown valueReference="106" dependencies="49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102"/>
  </ModelStructure>
</fmiModelDescription>
