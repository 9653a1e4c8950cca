<?xml version="1.0" encoding="UTF-8" ?>
<!-- Regular waves in shallower water, where Madsen's second-order wavemaker correction
     matters (issue 16: the second-order piston validated against second-order wavemaker
     theory). d = 0.1 m, T = 0.87 s (kd = 0.80, L = 0.785 m), H = 0.02 m at dp = 2 mm
     (H/dp = 10), kH/2 = 0.08, H/d = 0.2, Ursell number H L^2 / d^3 = 12.
     At this kd a first-order piston (waveorder 1) also radiates a free second harmonic of
     amplitude m1(2w) X2 = 0.70 mm (X2 the amplitude of Madsen's stroke), 40 % of the
     bound Stokes harmonic (1.75 mm); the two beat over 2 pi / (k(2w) - 2k) = 1.08 m, so the
     second harmonic of a first-order wave grows and shrinks by 0.70 mm along the flume, and
     that of a second-order one (waveorder 2, Madsen's stroke added) stays the bound one.
     Piston face at x = 0.1 m, end wall at x = 2.5 m, the damping zone from x = 1.2 m to the
     wall (1.3 m, 1.66 L; over 1.0 L, to a wall at 1.9 m, it reflected 3.1 % of the wave,
     over 1.66 L 0.2 %). 36 gauges every 0.02 m from 0.2 to 0.9 m from the piston face
     (a0.30 ... a1.00: two thirds of a beat). Solver settings of regular_waves2d_mild.xml.
     tests/validation/test_wavemaker_validation.cpp runs it with both orders. -->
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
            <definition dp="0.002" units_comment="metres (m)">
                <!-- lattice offset by dp/2: the real wall surfaces lie at x = 0, 1.9, z = 0
                     and on the piston face x = 0.1 -->
                <pointref x="-0.001" y="0" z="-0.001" />
                <pointmin x="-0.02" y="0" z="-0.02" />
                <pointmax x="2.54" y="0" z="0.25" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | dp</setshapemode>
                    <setdrawmode mode="full" />
                    <!-- flume (mkbound 0): bed and end walls, 0.2 m high -->
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <point x="-0.001" y="-1" z="-0.001" />
                        <size x="2.502" y="2" z="0.201" />
                    </drawbox>
                    <!-- piston (mkbound 10): 4 layers, its face at x = 0.1 m -->
                    <setmkbound mk="10" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.0925" y="-1" z="0.001" />
                        <size x="0.007" y="2" z="0.199" />
                    </drawbox>
                    <!-- still water 0.1 m deep (50 particle layers) in front of the piston -->
                    <setmkfluid mk="0" />
                    <fillbox x="0.8" y="0.0" z="0.05">
                        <modefill>void</modefill>
                        <point x="0.1" y="-1" z="0" />
                        <size x="2.4" y="2" z="0.1" />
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
                <piston>
                    <mkbound value="10" />
                    <start value="0" />
                    <duration value="0" comment="to the end of the run" />
                    <depth value="0.1" />
                    <pistondir x="1" y="0" z="0" />
                    <waveorder value="2" />
                    <waveheight value="0.02" />
                    <waveperiod value="0.87" />
                    <gainstroke value="1" />
                    <phase value="0" />
                    <ramp value="2" comment="periods" />
                    <savemotion xpos="0.25" zpos="-0.05" />
                </piston>
            </wavepaddles>
            <damping>
                <dampingzone>
                    <limitmin x="1.2" y="0" z="0" />
                    <limitmax x="2.5" y="0" z="0" />
                    <overlimit value="1" />
                    <redumax value="10" />
                    <factorxyz x="1" y="1" z="1" />
                </dampingzone>
            </damping>
            <gauges>
                <default>
                    <computedt value="0.005" />
                </default>
                <swl name="a0.30">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.30" y="0.0" z="0" />
                    <point2 x="0.30" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.32">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.32" y="0.0" z="0" />
                    <point2 x="0.32" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.34">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.34" y="0.0" z="0" />
                    <point2 x="0.34" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.36">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.36" y="0.0" z="0" />
                    <point2 x="0.36" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.38">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.38" y="0.0" z="0" />
                    <point2 x="0.38" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.40">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.40" y="0.0" z="0" />
                    <point2 x="0.40" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.42">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.42" y="0.0" z="0" />
                    <point2 x="0.42" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.44">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.44" y="0.0" z="0" />
                    <point2 x="0.44" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.46">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.46" y="0.0" z="0" />
                    <point2 x="0.46" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.48">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.48" y="0.0" z="0" />
                    <point2 x="0.48" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.50">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.50" y="0.0" z="0" />
                    <point2 x="0.50" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.52">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.52" y="0.0" z="0" />
                    <point2 x="0.52" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.54">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.54" y="0.0" z="0" />
                    <point2 x="0.54" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.56">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.56" y="0.0" z="0" />
                    <point2 x="0.56" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.58">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.58" y="0.0" z="0" />
                    <point2 x="0.58" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.60">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.60" y="0.0" z="0" />
                    <point2 x="0.60" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.62">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.62" y="0.0" z="0" />
                    <point2 x="0.62" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.64">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.64" y="0.0" z="0" />
                    <point2 x="0.64" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.66">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.66" y="0.0" z="0" />
                    <point2 x="0.66" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.68">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.68" y="0.0" z="0" />
                    <point2 x="0.68" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.70">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.70" y="0.0" z="0" />
                    <point2 x="0.70" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.72">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.72" y="0.0" z="0" />
                    <point2 x="0.72" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.74">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.74" y="0.0" z="0" />
                    <point2 x="0.74" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.76">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.76" y="0.0" z="0" />
                    <point2 x="0.76" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.78">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.78" y="0.0" z="0" />
                    <point2 x="0.78" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.80">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.80" y="0.0" z="0" />
                    <point2 x="0.80" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.82">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.82" y="0.0" z="0" />
                    <point2 x="0.82" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.84">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.84" y="0.0" z="0" />
                    <point2 x="0.84" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.86">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.86" y="0.0" z="0" />
                    <point2 x="0.86" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.88">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.88" y="0.0" z="0" />
                    <point2 x="0.88" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.90">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.90" y="0.0" z="0" />
                    <point2 x="0.90" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.92">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.92" y="0.0" z="0" />
                    <point2 x="0.92" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.94">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.94" y="0.0" z="0" />
                    <point2 x="0.94" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.96">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.96" y="0.0" z="0" />
                    <point2 x="0.96" y="0.0" z="0.16" />
                </swl>
                <swl name="a0.98">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.98" y="0.0" z="0" />
                    <point2 x="0.98" y="0.0" z="0.16" />
                </swl>
                <swl name="a1.00">
                    <pointdp coefdp="0.25" />
                    <point0 x="1.00" y="0.0" z="0" />
                    <point2 x="1.00" y="0.0" z="0.16" />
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
            <parameter key="TimeMax" value="7.05" comment="4.4-7.01 s (3 periods) is the steady state over the array" />
            <parameter key="TimeOut" value="0.1" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <parameter key="PartsOutMax" value="1" />
        </parameters>
    </execution>
</case>
