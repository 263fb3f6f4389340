<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlexGear" guid="{5cade3f1-ebe9-54a8-43d6-d959f6d6558f}" description="Compliant robotic landing gear of a VTOL UAV: rigid fuselage rolling about its centre, two flexible Euler-Bernoulli legs (FFRF, 2-term Ritz), reference-velocity PD roll control (Drones 2025, 9(6), 434)" author="FlexGear project" version="0.1.0" copyright="FlexGear project" license="MIT" generationTool="flexgear build-fmu" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FlexGear" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
      <DisplayUnit name="GPa" factor="1e-9"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg.m2/s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: the call succeeded but something needs attention"/>
    <Category name="logStatusDiscard" description="Why a call returned fmi2Discard (e.g. the integrator could not complete a step)"/>
    <Category name="logStatusError" description="Why a call returned fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Why a call returned fmi2Fatal (always logged)"/>
    <Category name="logCalls" description="One line per FMI function call"/>
    <Category name="logAll" description="All of the above and every model category"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="fuselage.mass" valueReference="1" description="Fuselage mass (informative: the hub model&apos;s centre is fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="fuselage.radius" valueReference="2" description="Fuselage radius: distance from the roll centre to the leg roots" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="fuselage.inertia" valueReference="3" description="Fuselage moment of inertia about its centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.225"/>
    </ScalarVariable>
    <ScalarVariable name="leg.length" valueReference="10" description="Length l of each flexible link" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="leg.thickness" valueReference="11" description="Thickness t of each link in the bending plane" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="leg.width" valueReference="12" description="Width w of each link" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="leg.links" valueReference="13" description="Number n of identical parallel links per leg (&gt;= 1), merged into one composite beam" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="leg.youngsModulus" valueReference="14" description="Young&apos;s modulus E of the link material (Ti-13 default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="GPa" min="0" start="114000000000"/>
    </ScalarVariable>
    <ScalarVariable name="leg.density" valueReference="15" description="Density of the link material" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" start="4820"/>
    </ScalarVariable>
    <ScalarVariable name="leg.yieldStrength" valueReference="16" description="Yield strength of the link material" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="MPa" min="0" start="1170000000"/>
    </ScalarVariable>
    <ScalarVariable name="leg.safetyFactor" valueReference="17" description="Safety factor: allowable stress = yield strength / safety factor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg.dampingRatio" valueReference="18" description="Damping ratio of the first leg mode (stiffness-proportional damping; 0 = undamped)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="leg.attachAngle" valueReference="19" description="Angle of the leg roots below the body x-axis (0 = paper geometry; in [-pi, pi])" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg.splayAngle" valueReference="20" description="Angle of the undeformed legs below the body x-axis (0 = horizontal legs; in [-pi, pi])" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="environment.gravity" valueReference="30" description="Gravitational acceleration, acting along -y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="model.nonlinear" valueReference="31" description="true: full FFRF model; false: the paper&apos;s linear model (constant inertia, no velocity-quadratic terms). For the default rig the roll differs by &lt; 2e-8 rad, and by &lt; 4e-7 rad within the Ritz range (docs/nonlinear_effect.png)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="model.holdRoll" valueReference="32" description="Test-rig mode: lock the fuselage roll at init.roll so only the legs move" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="init.roll" valueReference="40" description="Initial fuselage roll angle (counter-clockwise positive; in [-pi, pi])" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.rollRate" valueReference="41" description="Initial fuselage roll rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.legR.q1" valueReference="42" description="Initial right-leg Ritz coordinate q1 (the (x/l)^2 shape)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0075"/>
    </ScalarVariable>
    <ScalarVariable name="init.legR.q2" valueReference="43" description="Initial right-leg Ritz coordinate q2 (the (x/l)^3 shape)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="init.legL.q1" valueReference="44" description="Initial left-leg Ritz coordinate q1 (along the left leg&apos;s normal, which points down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0075"/>
    </ScalarVariable>
    <ScalarVariable name="init.legL.q2" valueReference="45" description="Initial left-leg Ritz coordinate q2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="reference.source" valueReference="50" description="Desired-roll source: 1 sinusoid (the paper&apos;s a sin(2 pi f t)), 2 deck (the inputs deck.roll, deck.rollRate, deck.rollAcceleration)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="reference.amplitude" valueReference="51" description="Amplitude a of the sinusoidal desired roll (in [-pi, pi])" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="reference.frequency" valueReference="52" description="Frequency f of the sinusoidal desired roll (&gt;= 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Hz" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="controller.lambda" valueReference="60" description="Reference-velocity gain lambda (&gt;= 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="controller.kd" valueReference="61" description="Derivative gain K_D (&gt;= 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="controller.kp" valueReference="62" description="Proportional gain K_P (&gt;= 0; 0 = pure reference-velocity form)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="controller.torqueLimit" valueReference="63" description="Symmetric saturation of the control torque (&gt;= 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" min="0" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="solver.relativeTolerance" valueReference="70" description="Relative tolerance of the integrator&apos;s local error (fmi2SetupExperiment&apos;s tolerance overrides it)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0" max="1" start="1e-8"/>
    </ScalarVariable>
    <ScalarVariable name="solver.absoluteTolerance" valueReference="71" description="Absolute tolerance of the local error, in state units (rad, m, rad/s, m/s)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0" start="1e-8"/>
    </ScalarVariable>
    <ScalarVariable name="solver.maxStep" valueReference="72" description="Largest internal integration step" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="deck.roll" valueReference="100" description="Desired roll when reference.source = deck (FlexGear frame: = -ship roll)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="deck.rollRate" valueReference="101" description="Rate of deck.roll" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="deck.rollAcceleration" valueReference="102" description="Acceleration of deck.roll" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance.torque" valueReference="103" description="External torque on the fuselage, counter-clockwise positive" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fuselage.roll" valueReference="200" description="Fuselage roll angle theta (counter-clockwise positive)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="fuselage.rollRate" valueReference="201" description="Fuselage roll rate" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="fuselage.rollAcceleration" valueReference="202" description="Fuselage roll acceleration" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="reference.roll" valueReference="203" description="Desired roll theta_d" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="reference.rollRate" valueReference="204" description="Desired roll rate" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="control.torque" valueReference="205" description="Saturated control torque u on the fuselage" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="control.error" valueReference="206" description="Tracking error theta - theta_d" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="legR.q1" valueReference="210" description="Right-leg Ritz coordinate q1" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="legR.q2" valueReference="211" description="Right-leg Ritz coordinate q2" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="legR.q1Rate" valueReference="212" description="Rate of legR.q1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="legR.q2Rate" valueReference="213" description="Rate of legR.q2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="legR.tipDeflection" valueReference="214" description="Right tip deflection along the leg normal (up for the paper geometry)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="legR.tipSlope" valueReference="215" description="Right tip slope relative to the undeformed leg" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="legR.rootMoment" valueReference="216" description="Bending moment at the right leg&apos;s root (whole leg)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="legR.rootStress" valueReference="217" description="Bending stress at the right leg&apos;s root (each link)" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="legR.stressRatio" valueReference="218" description="Right root stress over the allowable stress (&gt;= 1 means yield)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="legL.q1" valueReference="220" description="Left-leg Ritz coordinate q1" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="legL.q2" valueReference="221" description="Left-leg Ritz coordinate q2" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="legL.q1Rate" valueReference="222" description="Rate of legL.q1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="legL.q2Rate" valueReference="223" description="Rate of legL.q2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="legL.tipDeflection" valueReference="224" description="Left tip deflection along the leg normal (down for the paper geometry)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="legL.tipSlope" valueReference="225" description="Left tip slope relative to the undeformed leg" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="legL.rootMoment" valueReference="226" description="Bending moment at the left leg&apos;s root (whole leg)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="legL.rootStress" valueReference="227" description="Bending stress at the left leg&apos;s root (each link)" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="legL.stressRatio" valueReference="228" description="Left root stress over the allowable stress (&gt;= 1 means yield)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="230" description="Kinetic energy T of fuselage and legs" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.potential" valueReference="231" description="Elastic energy plus the legs&apos; gravity potential (from the centre&apos;s height)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.total" valueReference="232" description="energy.kinetic + energy.potential" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="angularMomentum" valueReference="233" description="Angular momentum about the fuselage centre" causality="output" variability="continuous">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <ScalarVariable name="power.input" valueReference="234" description="Power of control and disturbance torques, (u + tau) * rollRate" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="power.dissipated" valueReference="235" description="Power dissipated by structural damping in the legs" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.torque" valueReference="236" description="Torque of gravity on the legs about the centre" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="gear.totalInertia" valueReference="300" description="J = fuselage inertia + undeformed legs about the centre (the controller&apos;s inertia)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="leg.naturalFrequency" valueReference="301" description="First natural frequency of the clamped leg (Ritz)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="leg.mass" valueReference="302" description="Mass of one leg (all its links)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="leg.maxTipSlope" valueReference="303" description="Stress-limited tip slope of a link under a pure end moment (paper Eq. 23)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="gear.maxGroundAngle" valueReference="304" description="Largest ground angle the legs reach (PRB 1R, rigid offset = leg.length): at leg.maxTipSlope, or at the steepest pose when the legs may bend further" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
