<?xml version="1.0" encoding="UTF-8" ?>
<!-- Plane-strain slump (2-D): a rectangular column (0.40 m wide, 0.065 m high) of a concrete like
     the 3-D slump's (xml_cases/slump3d_Def.xml: 2300 kg/m^3, tau_y 50 Pa, Papanastasiou m = 1000 s,
     implicit viscosity, h = 1.3 dp) but mu_pl 20 Pa s, released at t = 0 (no gate) on a no-slip DBC
     plate 1.3 m wide, 3 particle layers. Thin-layer stoppage (no-slip base):
     h^2 = 2 tau_y (L - |x|) / (rho g); for this area L = 0.443 m, h0 = 4.4 cm (h0/L = 0.10).
     Why mu_pl 20 and a low column (1.5 h0): the collapse stays slow (peak kinetic energy gives
     rho U^2 / tau_y about 0.9) and comes to rest in about 6 s; at 100 Pa s it still crept at 8 mm/s
     after 5.5 s (at 50 Pa s the spread at dp 0.005 was within 0.6 % of
     that at 20). bench/slump2d_study.sh rewrites the plate's thickness per dp (3 layers) and derives
     the h0/L = 0.05 set (tau_y 12.5 Pa, mu_pl 5 Pa s, half the height). -->
<case app="FiberSPH">
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="1" />
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="2300" />
            <rhopgradient value="2" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="10" />
            <speedsound value="0" auto="true" />
            <coefh value="0.9192" comment="h = coefh sqrt(2) dp = 1.3 dp, as the 3-D case" />
            <cflnumber value="0.2" />
            <h value="0" auto="true" />
            <b value="0" auto="true" />
            <massbound value="0" auto="true" />
            <massfluid value="0" auto="true" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.005">
                <pointref x="0" y="0" z="0" comment="lattice through the origin at any dp: the plate top at z = 0" />
                <pointmin x="-0.7" y="0" z="-0.05" />
                <pointmax x="0.7" y="0" z="0.2" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="solid" comment="full would add the faces: a fluid row at z = 0 on the plate" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.65" y="0" z="-0.01" comment="plate: z = -2 dp .. 0" />
                        <size x="1.3" y="0" z="0.01" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.2" y="0" z="0.0001" comment="first fluid row at z = dp" />
                        <size x="0.4" y="0" z="0.0649" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="ViscoImplicit" value="1" comment="backward-Euler viscous term: no viscous time-step limit" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="3" />
            <parameter key="Visco" value="0" comment="unused: the phase gives the viscosity" />
            <parameter key="ViscoBoundFactor" value="1" comment="1 no slip, 0 free slip" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="TimeMax" value="12" comment="a cap: the run ends when the flow has stopped" />
            <parameter key="TimeOut" value="1" />
            <parameter key="StopKineticRatio" value="1e-5" comment="not 1e-6: at m = 1000 s the pile at its limit creeps at about 6e-6 of the peak for ever (front 1 mm/s at dp 0.005)" />
            <parameter key="StopKineticAfter" value="0.5" comment="past the kinetic energy's peak" />
            <parameter key="RhopOutMin" value="1600" />
            <parameter key="RhopOutMax" value="3000" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 100%" />
            </simulationdomain>
        </parameters>
        <special>
            <nnphases>
                <phase mkfluid="0">
                    <rhop value="2300" />
                    <visco value="0.0086957" comment="20 Pa s / 2300 kg/m^3" />
                    <tau_yield value="0.021739" comment="50 Pa / 2300 kg/m^3" />
                    <HBP_m value="1000" />
                    <HBP_n value="1" />
                </phase>
            </nnphases>
        </special>
    </execution>
</case>
