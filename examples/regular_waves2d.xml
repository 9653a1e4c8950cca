<?xml version="1.0" encoding="UTF-8" ?>
<!-- Regular waves from a piston with a damping zone at the far end (issue 16: the wavemaker
     and damping validation), the way DualSPHysics' wave examples are written:
     execution/special/wavepaddles/piston and execution/special/damping/dampingzone.
     Still water d = 0.1 m, T = 0.64 s (kd = 1.185, L = 0.53 m), H = 0.04 m made with
     waveorder 2 (Madsen 1971), dp = 4 mm: H/dp = 10, the coarsest resolution the issue
     allows. The wave is steep (kH/2 = 0.24, the steady wave's second harmonic is 25 % of its first),
     which is why the second-order paddle motion matters.
     Piston face (real surface) at x = 0.1 m; end wall at x = 1.7 m; the damping zone
     grows from x = 0.85 m (1.45 L before the wall) to full strength (redumax 10, the
     DualSPHysics default) at the wall. Gauges 0.25, 0.30 and 0.38 m from the piston
     face (x = 0.35, 0.40, 0.48: 0.1 L and 0.25 L apart, as Mansard & Funke 1980 advise)
     separate the incident and the reflected wave and measure the wavenumber; x = 1.2 is
     inside the damping zone.
     Solver: laminar viscosity (the scheme that keeps a wave best at H/dp = 10, docs/waves.md),
     DensityDT 3, mDBC, coefsound 10: c0 = 9.9 m/s is 30 times the largest orbital velocity,
     so the density varies by ~0.1 %, and the run takes half the steps of coefsound 20.
     tests/validation/test_wavemaker_validation.cpp runs it; docs/waves.md gives what it
     measures. -->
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
                     and on the piston face x = 0.1 -->
                <pointref x="-0.002" y="0" z="-0.002" />
                <pointmin x="-0.04" y="0" z="-0.04" />
                <pointmax x="1.74" y="0" z="0.3" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | dp</setshapemode>
                    <setdrawmode mode="full" />
                    <!-- flume (mkbound 0): bed and end walls, 0.2 m high -->
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <point x="-0.002" y="-1" z="-0.002" />
                        <size x="1.704" y="2" z="0.204" />
                    </drawbox>
                    <!-- piston (mkbound 10): 4 layers, its face at x = 0.1 m -->
                    <setmkbound mk="10" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.086" y="-1" z="0.002" />
                        <size x="0.012" y="2" z="0.198" />
                    </drawbox>
                    <!-- still water 0.1 m deep in front of the piston -->
                    <setmkfluid mk="0" />
                    <fillbox x="0.8" y="0.0" z="0.05">
                        <modefill>void</modefill>
                        <point x="0.1" y="-1" z="0" />
                        <size x="1.6" y="2" z="0.1" />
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
                    <waveheight value="0.04" />
                    <waveperiod value="0.64" />
                    <gainstroke value="1" />
                    <phase value="0" />
                    <ramp value="2" comment="periods" />
                    <savemotion xpos="0.25" zpos="-0.05" />
                </piston>
            </wavepaddles>
            <damping>
                <dampingzone>
                    <limitmin x="0.85" y="0" z="0" />
                    <limitmax x="1.7" y="0" z="0" />
                    <overlimit value="1" />
                    <redumax value="10" />
                    <factorxyz x="1" y="1" z="1" />
                </dampingzone>
            </damping>
            <gauges>
                <default>
                    <computedt value="0.005" />
                </default>
                <swl name="x0.35">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.35" y="0.0" z="0" />
                    <point2 x="0.35" y="0.0" z="0.18" />
                </swl>
                <swl name="x0.4">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.4" y="0.0" z="0" />
                    <point2 x="0.4" y="0.0" z="0.18" />
                </swl>
                <swl name="x0.48">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.48" y="0.0" z="0" />
                    <point2 x="0.48" y="0.0" z="0.18" />
                </swl>
                <!-- an array every 0.02 m from 0.06 to 0.76 m from the piston face (x = 0.16-0.86,
                     36 gauges): a wave this steep exchanges energy between its harmonics along
                     the flume with a period of about 0.5 m, so its height at one gauge depends
                     on where the gauge stands. The validation takes the 25 gauges a0.30-a0.78
                     (0.2-0.68 m from the face, one such period, clear of the paddle's local
                     waves) for its means and reports every one
                     (tests/validation/test_wavemaker_validation.cpp, docs/waves.md) -->
                <swl name="a0.16">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.16" y="0.0" z="0" />
                    <point2 x="0.16" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.18">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.18" y="0.0" z="0" />
                    <point2 x="0.18" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.20">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.20" y="0.0" z="0" />
                    <point2 x="0.20" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.22">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.22" y="0.0" z="0" />
                    <point2 x="0.22" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.24">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.24" y="0.0" z="0" />
                    <point2 x="0.24" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.26">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.26" y="0.0" z="0" />
                    <point2 x="0.26" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.28">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.28" y="0.0" z="0" />
                    <point2 x="0.28" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.30">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.30" y="0.0" z="0" />
                    <point2 x="0.30" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.32">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.32" y="0.0" z="0" />
                    <point2 x="0.32" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.34">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.34" y="0.0" z="0" />
                    <point2 x="0.34" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.36">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.36" y="0.0" z="0" />
                    <point2 x="0.36" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.38">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.38" y="0.0" z="0" />
                    <point2 x="0.38" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.40">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.40" y="0.0" z="0" />
                    <point2 x="0.40" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.42">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.42" y="0.0" z="0" />
                    <point2 x="0.42" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.44">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.44" y="0.0" z="0" />
                    <point2 x="0.44" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.46">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.46" y="0.0" z="0" />
                    <point2 x="0.46" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.48">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.48" y="0.0" z="0" />
                    <point2 x="0.48" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.50">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.50" y="0.0" z="0" />
                    <point2 x="0.50" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.52">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.52" y="0.0" z="0" />
                    <point2 x="0.52" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.54">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.54" y="0.0" z="0" />
                    <point2 x="0.54" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.56">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.56" y="0.0" z="0" />
                    <point2 x="0.56" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.58">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.58" y="0.0" z="0" />
                    <point2 x="0.58" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.60">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.60" y="0.0" z="0" />
                    <point2 x="0.60" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.62">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.62" y="0.0" z="0" />
                    <point2 x="0.62" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.64">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.64" y="0.0" z="0" />
                    <point2 x="0.64" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.66">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.66" y="0.0" z="0" />
                    <point2 x="0.66" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.68">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.68" y="0.0" z="0" />
                    <point2 x="0.68" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.70">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.70" y="0.0" z="0" />
                    <point2 x="0.70" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.72">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.72" y="0.0" z="0" />
                    <point2 x="0.72" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.74">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.74" y="0.0" z="0" />
                    <point2 x="0.74" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.76">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.76" y="0.0" z="0" />
                    <point2 x="0.76" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.78">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.78" y="0.0" z="0" />
                    <point2 x="0.78" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.80">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.80" y="0.0" z="0" />
                    <point2 x="0.80" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.82">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.82" y="0.0" z="0" />
                    <point2 x="0.82" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.84">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.84" y="0.0" z="0" />
                    <point2 x="0.84" y="0.0" z="0.18" />
                </swl>
                <swl name="a0.86">
                    <pointdp coefdp="0.25" />
                    <point0 x="0.86" y="0.0" z="0" />
                    <point2 x="0.86" y="0.0" z="0.18" />
                </swl>
                <swl name="x1.2">
                    <pointdp coefdp="0.25" />
                    <point0 x="1.2" y="0.0" z="0" />
                    <point2 x="1.2" y="0.0" z="0.18" />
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
            <parameter key="TimeMax" value="8" comment="12.5 periods: 4.5-8 s is the steady state at the gauges" />
            <parameter key="TimeOut" value="0.1" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <parameter key="PartsOutMax" value="1" />
        </parameters>
    </execution>
</case>
