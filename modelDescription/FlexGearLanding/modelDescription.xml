<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlexGearLanding" guid="{8f444aaa-27ef-cfd2-9c5f-3fd932293468}" description="Touchdown and levelling of a VTOL UAV on a rolling, heaving deck: free fuselage, compliant legs as pseudo-rigid-body chains (PRB 3R or Hencky), penalty contact with LuGre friction, belt-driven levelling, landing loads, slide and tip-over margin" author="FlexGear project" version="0.1.0" copyright="FlexGear project" license="MIT" generationTool="flexgear build-fmu" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FlexGearLanding" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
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
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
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
    <Unit name="kg.m/s">
      <BaseUnit kg="1" m="1" s="-1"/>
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
    <Unit name="s/m">
      <BaseUnit m="-1" s="1"/>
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
  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="fuselage.mass" valueReference="1" description="Fuselage mass m_f (legs and feet come on top)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="fuselage.radius" valueReference="2" description="Fuselage radius r: distance from the centre C to the leg roots" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="fuselage.inertia" valueReference="3" description="Fuselage moment of inertia J_f about its centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.225"/>
    </ScalarVariable>
    <ScalarVariable name="leg.length" valueReference="10" description="Length l of each flexible link" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="leg.thickness" valueReference="11" description="Thickness t of each link in the bending plane" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="leg.width" valueReference="12" description="Width w of each link" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" start="0.03"/>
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
    <ScalarVariable name="leg.dampingRatio" valueReference="18" description="Damping ratio zeta of the clamped leg&apos;s first mode (joint dampers c_j = 2 zeta k_j / omega_1; 0 = undamped)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="leg.attachAngle" valueReference="19" description="Angle of the leg roots below the body x-axis (in [-pi, pi])" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leg.splayAngle" valueReference="20" description="Angle of the undeformed legs below the body x-axis (&gt; 0 points the legs down; in [-pi, pi])" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="leg.chain" valueReference="21" description="Pseudo-rigid-body chain of each leg: 1 prb3r (Su 2009, three joints), 2 uniform (leg.joints joints)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="leg.joints" valueReference="22" description="Joints N of the uniform chain (&gt;= 1; leg.chain = 2): converges to the Euler-Bernoulli beam as N grows" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="foot.mass" valueReference="30" description="Point mass of each foot at the leg tip" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="foot.radius" valueReference="31" description="Radius of each foot&apos;s contact disc, centred at the tip" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="contact.stiffness" valueReference="40" description="Penalty stiffness k_c of the foot-deck contact" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="200000"/>
    </ScalarVariable>
    <ScalarVariable name="contact.damping" valueReference="41" description="Contact damping d_c, blended in over contact.transitionDepth (0 = elastic)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="500"/>
    </ScalarVariable>
    <ScalarVariable name="contact.transitionDepth" valueReference="42" description="Penetration delta_t over which the contact damping grows from 0 to d_c (continuous force at first contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="friction.static" valueReference="50" description="Static friction coefficient mu_s (&gt;= friction.coulomb; both 0 = no friction)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb" valueReference="51" description="Coulomb (sliding) friction coefficient mu_c, 0 &lt; mu_c &lt;= mu_s unless both are 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="friction.stribeckVelocity" valueReference="52" description="Stribeck velocity v_s of the LuGre friction curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="friction.sigma0" valueReference="53" description="LuGre bristle stiffness sigma_0 per unit normal force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" min="0" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="friction.sigma1" valueReference="54" description="LuGre bristle damping sigma_1 per unit normal force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/m" min="0" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="friction.sigma2" valueReference="55" description="LuGre viscous friction sigma_2 (only in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.thrustRatio" valueReference="60" description="Embedded rotor thrust along the body axis as a fraction of the total weight (vehicle.thrust adds to it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="environment.gravity" valueReference="61" description="Gravitational acceleration, acting along -y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="model.holdFuselage" valueReference="62" description="Test-rig mode: lock the fuselage&apos;s x, y and roll at their start values so only the legs move" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="controller.lambda" valueReference="70" description="Reference-velocity gain lambda (&gt;= 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="controller.kd" valueReference="71" description="Derivative gain K_D (&gt;= 0; J lambda + K_D above about 10 N.m.s/rad destabilises a leg mode)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="controller.kp" valueReference="72" description="Proportional gain K_P (&gt;= 0): the levelling stiffness" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" min="0" start="4000"/>
    </ScalarVariable>
    <ScalarVariable name="controller.torqueLimit" valueReference="73" description="Symmetric saturation u_max of the belt torque (&gt;= 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" min="0" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="controller.enabled" valueReference="74" description="true: active gear (the belt levels the fuselage); false: passive gear (u = 0)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="controller.engage" valueReference="75" description="When the levelling loop engages: 1 at the first touchdown (weight on wheels), 0 at the start time" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="controller.rampTime" valueReference="76" description="Time over which u ramps up after engaging, u * min(1, (t - t_engage)/rampTime); 0 = no ramp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="reference.source" valueReference="80" description="Desired-roll source: 0 level, 1 sinusoid (reference.amplitude, .frequency), 2 deck (deck.roll, .rollRate, .rollAcceleration), 3 input (reference.roll, .rollRate, .rollAcceleration)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference.amplitude" valueReference="81" description="Amplitude a of the sinusoidal desired roll (reference.source = 1; in [-pi, pi])" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="reference.frequency" valueReference="82" description="Frequency f of the sinusoidal desired roll (&gt;= 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Hz" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="init.clearance" valueReference="90" description="Gap between the lowest foot and the deck at the start (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="init.sinkRate" valueReference="91" description="Downward speed of the fuselage at the start (inertial, &gt; 0 descending)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="init.lateralVelocity" valueReference="92" description="Inertial x speed of the fuselage at the start (&gt; 0 to starboard)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.offset" valueReference="93" description="Start position along the deck from the landing spot (deck.x, deck.y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.roll" valueReference="94" description="Fuselage roll at the start (inertial, counter-clockwise positive; in [-pi, pi])" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.rollRate" valueReference="95" description="Fuselage roll rate at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.relativeTolerance" valueReference="100" description="Relative tolerance of the integrator&apos;s local error (fmi2SetupExperiment&apos;s tolerance overrides it)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0" max="1" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver.absoluteTolerance" valueReference="101" description="Absolute tolerance of the local error, in state units (m, rad, m/s, rad/s)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver.maxStep" valueReference="102" description="Largest internal integration step" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="deck.x" valueReference="200" description="Horizontal position of the landing spot D (= DeckMotion sway, &gt; 0 to starboard)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="deck.y" valueReference="201" description="Height of the landing spot D (= -DeckMotion heave, &gt; 0 up)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="deck.roll" valueReference="202" description="Deck roll phi, counter-clockwise positive seen from astern (= -DeckMotion roll)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="deck.xRate" valueReference="203" description="Rate of deck.x (= DeckMotion swayRate)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="deck.yRate" valueReference="204" description="Rate of deck.y (= -DeckMotion heaveRate)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="deck.rollRate" valueReference="205" description="Rate of deck.roll (= -DeckMotion rollRate)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="deck.rollAcceleration" valueReference="206" description="Acceleration of deck.roll (= -DeckMotion rollAcceleration; the deck reference uses it)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.thrust" valueReference="210" description="Rotor thrust along the body axis from a flight model, added to vehicle.thrustRatio times the weight" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.lateralForce" valueReference="211" description="Inertial x force on the fuselage at its centre" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.torque" valueReference="212" description="Roll torque on the fuselage, counter-clockwise positive" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference.roll" valueReference="220" description="Desired roll when reference.source = 3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference.rollRate" valueReference="221" description="Rate of reference.roll" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference.rollAcceleration" valueReference="222" description="Acceleration of reference.roll" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fuselage.x" valueReference="300" description="Horizontal position of the fuselage centre C" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="fuselage.y" valueReference="301" description="Height of the fuselage centre C" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="fuselage.roll" valueReference="302" description="Fuselage roll theta (inertial, counter-clockwise positive)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="fuselage.xRate" valueReference="303" description="Horizontal velocity of C" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="fuselage.yRate" valueReference="304" description="Vertical velocity of C" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="fuselage.rollRate" valueReference="305" description="Fuselage roll rate" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="footR.normalForce" valueReference="310" description="Deck normal force on the right foot (penalty contact, &gt;= 0)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="footR.frictionForce" valueReference="311" description="Deck friction force on the right foot along the deck (LuGre)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="footR.penetration" valueReference="312" description="Penetration of the right foot into the deck" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="footR.slipVelocity" valueReference="313" description="Velocity of the right foot&apos;s contact point along the deck, relative to the deck" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="footR.inContact" valueReference="314" description="The right foot touches the deck" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="footR.position.x" valueReference="315" description="Horizontal position of the right foot&apos;s centre" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="footR.position.y" valueReference="316" description="Height of the right foot&apos;s centre" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="footL.normalForce" valueReference="320" description="Deck normal force on the left foot (penalty contact, &gt;= 0)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="footL.frictionForce" valueReference="321" description="Deck friction force on the left foot along the deck (LuGre)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="footL.penetration" valueReference="322" description="Penetration of the left foot into the deck" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="footL.slipVelocity" valueReference="323" description="Velocity of the left foot&apos;s contact point along the deck, relative to the deck" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="footL.inContact" valueReference="324" description="The left foot touches the deck" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="footL.position.x" valueReference="325" description="Horizontal position of the left foot&apos;s centre" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="footL.position.y" valueReference="326" description="Height of the left foot&apos;s centre" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="legR.rootMoment" valueReference="330" description="Bending moment at the right leg&apos;s clamp (whole leg)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="legR.maxStress" valueReference="331" description="Largest bending stress of the right leg&apos;s links, over the root and the joints" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="legR.stressRatio" valueReference="332" description="legR.maxStress over the allowable stress (&gt;= 1 means yield)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="legR.tipDeflection" valueReference="333" description="Right tip displacement normal to the undeformed leg, in the body frame" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="legL.rootMoment" valueReference="340" description="Bending moment at the left leg&apos;s clamp (whole leg)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="legL.maxStress" valueReference="341" description="Largest bending stress of the left leg&apos;s links, over the root and the joints" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="legL.stressRatio" valueReference="342" description="legL.maxStress over the allowable stress (&gt;= 1 means yield)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="legL.tipDeflection" valueReference="343" description="Left tip displacement normal to the undeformed leg, in the body frame" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="fuselage.rollRelativeToDeck" valueReference="350" description="Fuselage roll relative to the deck, theta - phi" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="fuselage.deckClearance" valueReference="351" description="Height of the fuselage&apos;s lowest point above the deck, (C - D).n - r (&lt; 0: the fuselage hits the deck)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="stability.margin" valueReference="352" description="Distance along the deck from the centre of mass&apos;s projection to the nearer end of the contact segment (&gt; 0 inside: stable)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="gear.force.x" valueReference="353" description="Horizontal force of legs and belt on the fuselage" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="gear.force.y" valueReference="354" description="Vertical force of legs and belt on the fuselage" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="gear.torque" valueReference="355" description="Torque of legs and belt on the fuselage about its centre" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="actuator.tipMoment" valueReference="356" description="Belt moment M_R on the right leg&apos;s last segment (M_L = M_R = -u/2)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="control.torque" valueReference="357" description="Net levelling torque u of the belt on the fuselage (ramped, saturated)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="control.error" valueReference="358" description="Levelling error theta - theta_d" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="control.desiredRoll" valueReference="359" description="Desired roll theta_d of the source reference.source" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="360" description="Kinetic energy of fuselage, legs and feet" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.potential" valueReference="361" description="Gravity, spring and contact potential energy" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.total" valueReference="362" description="energy.kinetic + energy.potential" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.dissipated" valueReference="363" description="Energy dissipated so far by joint dampers, contact damping and friction" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.input" valueReference="364" description="Work done so far by thrust, vehicle inputs, belt and deck: energy.total(t) - energy.total(0) = energy.input - energy.dissipated" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="power.input" valueReference="365" description="Power of thrust, vehicle inputs, belt actuator and the moving deck" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="power.dissipated" valueReference="366" description="Rate of energy.dissipated" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="momentum.x" valueReference="370" description="Horizontal linear momentum of the whole vehicle" causality="output" variability="continuous">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="momentum.y" valueReference="371" description="Vertical linear momentum of the whole vehicle" causality="output" variability="continuous">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="angularMomentum" valueReference="372" description="Angular momentum of the whole vehicle about the origin" causality="output" variability="continuous">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <ScalarVariable name="landing.touchdownTime" valueReference="380" description="Time of the first contact of a foot with the deck (-1 before)" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="landing.maxStressRatio" valueReference="381" description="Largest stress ratio of either leg so far" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="landing.maxNormalForce" valueReference="382" description="Largest normal force on either foot so far" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="landing.maxSlide" valueReference="383" description="Largest distance the midpoint of the contact points has moved along the deck since both feet touched (the gear sliding)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="landing.maxSpread" valueReference="384" description="Largest change of the feet&apos;s distance along the deck since both touched (the legs spreading under load)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="landing.maxRollError" valueReference="385" description="Largest |theta - theta_d| since the first touchdown" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="landing.tippedOver" valueReference="386" description="Latched: |theta - phi| exceeded 60 deg or the fuselage touched the deck" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="gear.totalInertia" valueReference="500" description="Roll inertia J about C of fuselage, stubs, straight legs and feet (the controller&apos;s inertia)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="gear.totalMass" valueReference="501" description="Mass of fuselage, both legs and both feet (the weight is gear.totalMass times environment.gravity)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="leg.mass" valueReference="502" description="Mass of one leg (all its links, without the foot)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="leg.naturalFrequency" valueReference="503" description="First natural frequency of the clamped leg as a beam, 3.5160 sqrt(EI/(mu l^4)) / (2 pi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="leg.maxTipSlope" valueReference="504" description="Stress-limited tip slope of a link under a pure end moment (paper Eq. 23)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
