<?xml version="1.0" encoding="UTF-8" ?>
<!-- Regular waves from a flap (issue 16: the wavemaker validation), in the flume of
     regular_waves2d_mild.xml: H = 0.04 m at dp = 4 mm (H/dp = 10) in d = 0.148 m with
     T = 0.78 s (kd = 1.18, L = 0.79 m, kH/2 = 0.16). The paddle (4 layers, its wet face at
     x = 0.1 m) turns about a hinge on that face at the bed (variabledraft 0): the flap's linear
     transfer function H/S = 0.63 asks for a stroke S = 6.4 cm at the still water, a swing of
     +/- 12 degrees. End wall at x = 1.9 m, the damping zone from x = 1.0 m (1.1 L) to the wall;
     gauges 0.35, 0.43 and 0.55 m from the paddle's rest face. Same solver settings as the
     piston cases. tests/validation/test_wavemaker_validation.cpp runs it. -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <rhopgradient value="2" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="10" />
            <speedsound value="0" auto="true" />
            <coefh value="1.2" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.004" units_comment="metres (m)">
                <!-- lattice offset by dp/2: the real wall surfaces lie at x = 0, 1.7, z = 0
                     and on the flap face x = 0.1 -->
                <pointref x="-0.002" y="0" z="-0.002" />
                <pointmin x="-0.04" y="0" z="-0.04" />
                <pointmax x="1.94" y="0" z="0.35" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | dp</setshapemode>
                    <setdrawmode mode="full" />
                    <!-- flume (mkbound 0): bed and end walls, 0.25 m high -->
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <point x="-0.002" y="-1" z="-0.002" />
                        <size x="1.904" y="2" z="0.254" />
                    </drawbox>
                    <!-- flap (mkbound 10): 4 layers, its face at x = 0.1 m -->
                    <setmkbound mk="10" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.086" y="-1" z="0.002" />
                        <size x="0.012" y="2" z="0.248" />
                    </drawbox>
                    <!-- still water 0.148 m deep (37 particle layers) in front of the flap -->
                    <setmkfluid mk="0" />
                    <fillbox x="0.8" y="0.0" z="0.07">
                        <modefill>void</modefill>
                        <point x="0.1" y="-1" z="0" />
                        <size x="1.8" y="2" z="0.148" />
                    </fillbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="10">
                <begin mov="1" start="0" />
                <mvnull id="1" />
            </objreal>
        </motion>
    </casedef>
    <execution>
        <special>
            <wavepaddles>
                <flap>
                    <mkbound value="10" />
                    <start value="0" />
                    <duration value="0" comment="to the end of the run" />
                    <depth value="0.148" />
                    <variabledraft value="0" comment="hinge on the bed" />
                    <flapaxis0 x="0.1" y="0" z="0" />
                    <flapaxis1 x="0.1" y="1" z="0" />
                    <waveheight value="0.04" />
                    <waveperiod value="0.78" />
                    <gainstroke value="1" />
                    <phase value="0" />
                    <ramp value="2" comment="periods" />
                    <savemotion xpos="0.25" zpos="-0.05" />
                </flap>
            </wavepaddles>
            <damping>
                <dampingzone>
                    <limitmin x="1.0" y="0" z="0" />
                    <limitmax x="1.9" y="0" z="0" />
                    <overlimit value="1" />
                    <redumax value="10" />
                    <factorxyz x="1" y="1" z="1" />
                </dampingzone>
            </damping>
            <gauges>
                <default>
                    <computedt value="0.005" />
                </default>
                <swl name="x0.45">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.45" y="0.0" z="0" />
                    <point2 x="0.45" y="0.0" z="0.24" />
                </swl>
                <swl name="x0.53">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.53" y="0.0" z="0" />
                    <point2 x="0.53" y="0.0" z="0.24" />
                </swl>
                <swl name="x0.65">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.65" y="0.0" z="0" />
                    <point2 x="0.65" y="0.0" z="0.24" />
                </swl>
                <swl name="x1.4">
                    <pointdp coefdp="0.25" />
                    <point0 x="1.4" y="0.0" z="0" />
                    <point2 x="1.4" y="0.0" z="0.24" />
                </swl>
            </gauges>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="Symplectic" />
            <parameter key="Kernel" value="2" comment="Wendland" />
            <parameter key="ViscoTreatment" value="3" comment="Laminar" />
            <parameter key="Visco" value="0.000001" comment="water's kinematic viscosity" />
            <parameter key="ViscoBoundFactor" value="0" />
            <parameter key="DensityDT" value="3" comment="Fourtakas (full)" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Boundary" value="2" comment="mDBC" />
            <parameter key="SlipMode" value="1" />
            <parameter key="Shifting" value="0" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtFixed" value="0" />
            <parameter key="TimeMax" value="9" comment="11.5 periods: 6-9 s is the steady state at the gauges" />
            <parameter key="TimeOut" value="0.1" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <parameter key="PartsOutMax" value="1" />
        </parameters>
    </execution>
</case>
