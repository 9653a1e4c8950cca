<?xml version="1.0" encoding="UTF-8" ?>
<!-- For `surge gencase --check`: one element of each class. Used: the constants, the     -->
<!-- drawing, the parameters. Used differently: <normals> and its <norplane>, drawbeach.  -->
<!-- Ignored: mkorientbound, masspart, a switched-off element, an attribute Surge does    -->
<!-- not read, an output-only parameter. Refused: densitymesh, drawellipsoid.             -->
<case>
    <casedef>
        <constantsdef>
            <rhop0 value="1000" />
            <coefh value="1.0" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9">
            <mkorientbound mk="0" orient="YxZ" />
        </mkconfig>
        <geometry>
            <definition dp="0.02">
                <pointmin x="-0.1" y="0" z="-0.1" />
                <pointmax x="1.1" y="0" z="0.8" />
            </definition>
            <commands>
                <mainlist>
                    <setmkfluid mk="0" />
                    <drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="0" /><size x="0.3" y="2" z="0.3" /></drawbox>
                    <setmkbound mk="0" />
                    <drawbox colour="grey"><boxfill>bottom | left | right</boxfill><point x="0" y="-1" z="0" /><size x="1" y="2" z="0.6" /></drawbox>
                    <setmkbound mk="1" />
                    <drawbeach><point x="0.6" y="0" z="0" /><point x="1" y="0" z="0" /><point x="1" y="0" z="0.2" /></drawbeach>
                    <setmkbound mk="2" />
                    <drawbox><boxfill>solid</boxfill><point x="0.4" y="-1" z="0.1" /><size x="0.06" y="2" z="0.06" /></drawbox>
                    <drawellipsoid radius="0.05"><point x="0.5" y="0" z="0.5" /></drawellipsoid>
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="2" rhopbody="2000"><masspart value="0.1" /></floating>
        </floatings>
        <_floatings>
            <floating mkbound="2" rhopbody="3000" />
        </_floatings>
        <initials>
            <densitymesh mkfluid="0" />
        </initials>
        <normals>
            <norplane mkbound="0"><point x="0" y="0" z="0" /><normal x="0" y="0" z="1" /></norplane>
        </normals>
    </casedef>
    <execution>
        <parameters>
            <parameter key="TimeMax" value="1" />
            <parameter key="SavePosDouble" value="0" />
        </parameters>
    </execution>
</case>
