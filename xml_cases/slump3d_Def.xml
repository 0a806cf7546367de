<?xml version="1.0" encoding="UTF-8" ?>
<!-- Slump-flow test (3-D, EN 12350-8): an Abrams cone (base diameter 200 mm, top 100 mm, height
     300 mm) of fresh self-compacting concrete on a round plate of radius 0.38 m (three particle
     layers); the mould (mk 1, 20 mm thick, drawn as 30 stacked rings) waits 0.05 s and is lifted at
     0.3 m/s for 1.2 s (its lower edge passes the cone's initial top at 1.08 s; the slumping concrete
     has left it well before).
     Concrete: density 2300 kg/m^3, yield stress 50 Pa, plastic viscosity 100 Pa s (a viscous SCC).
     Why so viscous: Roussel & Coussot's relation is the quasi-static stoppage, where the layer stops
     as soon as its base stress falls to tau_y. At 20 Pa s the concrete spreads at about 1 m/s
     (rho U^2 / tau_y ~ 50: inertia rules) and overshoots that state: +18 % at dp 0.015 with the fluid
     reaching the plate's edge; at 100 Pa s the spread creeps to rest.
     Bingham-Papanastasiou with m = 1000 s: below yield the regularised fluid creeps at a shear rate of
     about (tau / tau_y) / m, so the flow really stops (the run ends when the kinetic energy has fallen
     below 1e-6 of its peak, StopKineticRatio; at m = 100 s it was still creeping at 3e-6 after 6 s).
     Implicit viscosity (ViscoImplicit) keeps the time step at the acoustic limit instead of
     0.125 h^2 / nu_max (150 times smaller at dp 0.01).
     coefh 0.75 (h = 1.3 dp instead of DualSPHysics' usual 1.73 dp): the final layer is only 3.7 cm
     thick, and with the wider kernel the spread at dp 0.02 came out 34 % short instead of 12 %
     (bench/results/slump_study.md).
     The concrete starts on the body-centred lattice (lattice fluid="2"): started on the cubic one,
     a viscous plug slides most easily along the lattice rows and the spread went four-fold (0.28-0.38 m
     over the sectors at dp 0.015); the body-centred start stays round at every dp.
     The spread radius at rest is the test's result; Roussel & Coussot's thin-layer relation
     tau_y = 225 rho g Omega^2 / (128 pi^2 R^5) gives R = 0.30 m (spread diameter 0.60 m) for this
     volume, with a layer 3.6 cm thick at the centre (h0/R = 0.12: thin). -->
<case app="FiberSPH">
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="2" comment="body-centred concrete: on the cubic lattice the spread went four-fold from dp 0.015, see the header" />
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="2300" />
            <rhopgradient value="2" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="10" />
            <speedsound value="0" auto="true" />
            <coefh value="0.75" comment="h = 1.3 dp: resolves the thin final layer, see the header" />
            <cflnumber value="0.2" />
            <h value="0" auto="true" />
            <b value="0" auto="true" />
            <massbound value="0" auto="true" />
            <massfluid value="0" auto="true" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.01">
                <pointmin x="-0.45" y="-0.45" z="-0.05" />
                <pointmax x="0.45" y="0.45" z="0.4" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="solid" />
                    <setmkbound mk="0" />
                    <drawcylinder radius="0.38">
                        <point x="0" y="0" z="-0.02" />
                        <point x="0" y="0" z="0" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.11917">
                        <point x="0" y="0" z="0.01000" />
                        <point x="0" y="0" z="0.02000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.09917">
                        <point x="0" y="0" z="0.01000" />
                        <point x="0" y="0" z="0.02000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.11750">
                        <point x="0" y="0" z="0.02000" />
                        <point x="0" y="0" z="0.03000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.09750">
                        <point x="0" y="0" z="0.02000" />
                        <point x="0" y="0" z="0.03000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.11583">
                        <point x="0" y="0" z="0.03000" />
                        <point x="0" y="0" z="0.04000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.09583">
                        <point x="0" y="0" z="0.03000" />
                        <point x="0" y="0" z="0.04000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.11417">
                        <point x="0" y="0" z="0.04000" />
                        <point x="0" y="0" z="0.05000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.09417">
                        <point x="0" y="0" z="0.04000" />
                        <point x="0" y="0" z="0.05000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.11250">
                        <point x="0" y="0" z="0.05000" />
                        <point x="0" y="0" z="0.06000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.09250">
                        <point x="0" y="0" z="0.05000" />
                        <point x="0" y="0" z="0.06000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.11083">
                        <point x="0" y="0" z="0.06000" />
                        <point x="0" y="0" z="0.07000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.09083">
                        <point x="0" y="0" z="0.06000" />
                        <point x="0" y="0" z="0.07000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.10917">
                        <point x="0" y="0" z="0.07000" />
                        <point x="0" y="0" z="0.08000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.08917">
                        <point x="0" y="0" z="0.07000" />
                        <point x="0" y="0" z="0.08000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.10750">
                        <point x="0" y="0" z="0.08000" />
                        <point x="0" y="0" z="0.09000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.08750">
                        <point x="0" y="0" z="0.08000" />
                        <point x="0" y="0" z="0.09000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.10583">
                        <point x="0" y="0" z="0.09000" />
                        <point x="0" y="0" z="0.10000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.08583">
                        <point x="0" y="0" z="0.09000" />
                        <point x="0" y="0" z="0.10000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.10417">
                        <point x="0" y="0" z="0.10000" />
                        <point x="0" y="0" z="0.11000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.08417">
                        <point x="0" y="0" z="0.10000" />
                        <point x="0" y="0" z="0.11000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.10250">
                        <point x="0" y="0" z="0.11000" />
                        <point x="0" y="0" z="0.12000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.08250">
                        <point x="0" y="0" z="0.11000" />
                        <point x="0" y="0" z="0.12000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.10083">
                        <point x="0" y="0" z="0.12000" />
                        <point x="0" y="0" z="0.13000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.08083">
                        <point x="0" y="0" z="0.12000" />
                        <point x="0" y="0" z="0.13000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.09917">
                        <point x="0" y="0" z="0.13000" />
                        <point x="0" y="0" z="0.14000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.07917">
                        <point x="0" y="0" z="0.13000" />
                        <point x="0" y="0" z="0.14000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.09750">
                        <point x="0" y="0" z="0.14000" />
                        <point x="0" y="0" z="0.15000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.07750">
                        <point x="0" y="0" z="0.14000" />
                        <point x="0" y="0" z="0.15000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.09583">
                        <point x="0" y="0" z="0.15000" />
                        <point x="0" y="0" z="0.16000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.07583">
                        <point x="0" y="0" z="0.15000" />
                        <point x="0" y="0" z="0.16000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.09417">
                        <point x="0" y="0" z="0.16000" />
                        <point x="0" y="0" z="0.17000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.07417">
                        <point x="0" y="0" z="0.16000" />
                        <point x="0" y="0" z="0.17000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.09250">
                        <point x="0" y="0" z="0.17000" />
                        <point x="0" y="0" z="0.18000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.07250">
                        <point x="0" y="0" z="0.17000" />
                        <point x="0" y="0" z="0.18000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.09083">
                        <point x="0" y="0" z="0.18000" />
                        <point x="0" y="0" z="0.19000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.07083">
                        <point x="0" y="0" z="0.18000" />
                        <point x="0" y="0" z="0.19000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.08917">
                        <point x="0" y="0" z="0.19000" />
                        <point x="0" y="0" z="0.20000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.06917">
                        <point x="0" y="0" z="0.19000" />
                        <point x="0" y="0" z="0.20000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.08750">
                        <point x="0" y="0" z="0.20000" />
                        <point x="0" y="0" z="0.21000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.06750">
                        <point x="0" y="0" z="0.20000" />
                        <point x="0" y="0" z="0.21000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.08583">
                        <point x="0" y="0" z="0.21000" />
                        <point x="0" y="0" z="0.22000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.06583">
                        <point x="0" y="0" z="0.21000" />
                        <point x="0" y="0" z="0.22000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.08417">
                        <point x="0" y="0" z="0.22000" />
                        <point x="0" y="0" z="0.23000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.06417">
                        <point x="0" y="0" z="0.22000" />
                        <point x="0" y="0" z="0.23000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.08250">
                        <point x="0" y="0" z="0.23000" />
                        <point x="0" y="0" z="0.24000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.06250">
                        <point x="0" y="0" z="0.23000" />
                        <point x="0" y="0" z="0.24000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.08083">
                        <point x="0" y="0" z="0.24000" />
                        <point x="0" y="0" z="0.25000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.06083">
                        <point x="0" y="0" z="0.24000" />
                        <point x="0" y="0" z="0.25000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.07917">
                        <point x="0" y="0" z="0.25000" />
                        <point x="0" y="0" z="0.26000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.05917">
                        <point x="0" y="0" z="0.25000" />
                        <point x="0" y="0" z="0.26000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.07750">
                        <point x="0" y="0" z="0.26000" />
                        <point x="0" y="0" z="0.27000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.05750">
                        <point x="0" y="0" z="0.26000" />
                        <point x="0" y="0" z="0.27000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.07583">
                        <point x="0" y="0" z="0.27000" />
                        <point x="0" y="0" z="0.28000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.05583">
                        <point x="0" y="0" z="0.27000" />
                        <point x="0" y="0" z="0.28000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.07417">
                        <point x="0" y="0" z="0.28000" />
                        <point x="0" y="0" z="0.29000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.05417">
                        <point x="0" y="0" z="0.28000" />
                        <point x="0" y="0" z="0.29000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.07250">
                        <point x="0" y="0" z="0.29000" />
                        <point x="0" y="0" z="0.30000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.05250">
                        <point x="0" y="0" z="0.29000" />
                        <point x="0" y="0" z="0.30000" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.07083">
                        <point x="0" y="0" z="0.30000" />
                        <point x="0" y="0" z="0.31000" />
                    </drawcylinder>
                    <setmkfluid mk="0" />
                    <drawcylinder radius="0.05083">
                        <point x="0" y="0" z="0.30000" />
                        <point x="0" y="0" z="0.31000" />
                    </drawcylinder>
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="1">
                <begin mov="1" start="0" />
                <wait id="1" duration="0.05" next="2" />
                <mvrect id="2" duration="1.2">
                    <vel x="0" y="0" z="0.3" />
                </mvrect>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="ViscoImplicit" value="1" comment="backward-Euler viscous term: no viscous time-step limit" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="3" />
            <parameter key="Visco" value="0" comment="unused: the phase gives the viscosity" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="TimeMax" value="12.0" comment="a cap: the run ends when the flow has stopped (7.25 s at dp 0.007)" />
            <parameter key="TimeOut" value="0.1" />
            <parameter key="StopKineticRatio" value="1e-6" comment="end when the kinetic energy is below 1e-6 of its peak" />
            <parameter key="StopKineticAfter" value="0.5" comment="not before the flow has left the mould (which clears the concrete by about 0.35 s)" />
            <parameter key="RhopOutMin" value="1600" />
            <parameter key="RhopOutMax" value="3000" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 300%" />
            </simulationdomain>
        </parameters>
        <special>
            <nnphases>
                <phase mkfluid="0">
                    <rhop value="2300" />
                    <visco value="0.043478" comment="100 Pa s / 2300 kg/m^3" />
                    <tau_yield value="0.021739" comment="50 Pa / 2300 kg/m^3" />
                    <HBP_m value="1000" />
                    <HBP_n value="1" />
                </phase>
            </nnphases>
        </special>
    </execution>
</case>
