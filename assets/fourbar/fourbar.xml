<?xml version="1.0" encoding="UTF-8" standalone="no" ?>
<!-- A planar crank-rocker four-bar in SI units, written by hand for Lagrange's tests
     (not exported by any CAD tool; see README.md). Links: ground 0.30 m, crank 0.10 m,
     coupler 0.35 m, rocker 0.25 m (Grashof: 0.10 + 0.35 < 0.30 + 0.25, the crank turns
     fully); steel bars 20 mm x 10 mm; crank at 60 degrees. Joint axes along z, so the
     first-generation default gravity (0, -9.81, 0) lies in the plane of motion. -->
<PhysicalModelingXMLFile>

  <formatVersion>"1.0.4"</formatVersion>

  <internalVersion>1</internalVersion>

  <createdUsing>"written by hand for Lagrange"</createdUsing>

  <createdFrom>"none"</createdFrom>

  <createdOn>"2026-12-17"</createdOn>

  <createdBy>"Lagrange maintainers"</createdBy>

  <name>"FOURBAR"</name>

  <SimMechanics>
    <name>"FOURBAR"</name>
    <nodeID>"FOURBAR"</nodeID>
    <bodies>
      <Body>
        <name>"Base"</name>
        <nodeID>"Base"</nodeID>
        <status>""</status>
        <mass>0.468</mass>
        <massUnits>"kg"</massUnits>
        <inertia>1.9500000000000003e-05,0.0,0.0,0.0,0.0035139000000000004,0.0,0.0,0.0,0.0035256000000000003</inertia>
        <inertiaUnits>"kg*m^2"</inertiaUnits>
        <volume>6e-05</volume>
        <volumeUnits>"m^3"</volumeUnits>
        <surfaceArea>0</surfaceArea>
        <surfaceAreaUnits>"m^2"</surfaceAreaUnits>
        <frames>
          <Frame>
            <name>"CG"</name>
            <nodeID>"CG"</nodeID>
            <position>0.15,0.0,-0.01</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>1.0,0.0,0.0,-0.0,1.0,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
          <Frame>
            <name>"CS1"</name>
            <nodeID>"CS1"</nodeID>
            <position>0.0,0.0,0.0</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>1.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
          <Frame ref="1">
            <name>"CS2"</name>
            <nodeID>"CS2"</nodeID>
            <position>0.0,0.0,0.0</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>1.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
          <Frame ref="2">
            <name>"CS3"</name>
            <nodeID>"CS3"</nodeID>
            <position>0.0,0.0,0.0</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>1.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
          <Frame ref="3">
            <name>"CS4"</name>
            <nodeID>"CS4"</nodeID>
            <position>0.3,0.0,0.0</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>1.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
        </frames>
        <geometryFileName>""</geometryFileName>
      </Body>
      <Body>
        <name>"Crank"</name>
        <nodeID>"Crank"</nodeID>
        <status>""</status>
        <mass>0.156</mass>
        <massUnits>"kg"</massUnits>
        <inertia>6.5e-06,0.0,0.0,0.0,0.00013130000000000002,0.0,0.0,0.0,0.0001352</inertia>
        <inertiaUnits>"kg*m^2"</inertiaUnits>
        <volume>2e-05</volume>
        <volumeUnits>"m^3"</volumeUnits>
        <surfaceArea>0</surfaceArea>
        <surfaceAreaUnits>"m^2"</surfaceAreaUnits>
        <frames>
          <Frame>
            <name>"CG"</name>
            <nodeID>"CG"</nodeID>
            <position>0.02500000000000001,0.04330127018922193,0.01</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>0.5000000000000001,0.8660254037844386,0.0,-0.8660254037844386,0.5000000000000001,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
          <Frame>
            <name>"CS1"</name>
            <nodeID>"CS1"</nodeID>
            <position>0.0,0.0,0.0</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>1.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
          <Frame ref="4">
            <name>"CS2"</name>
            <nodeID>"CS2"</nodeID>
            <position>0.0,0.0,0.0</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>1.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
          <Frame ref="5">
            <name>"CS3"</name>
            <nodeID>"CS3"</nodeID>
            <position>0.05000000000000002,0.08660254037844387,0.0</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>1.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
        </frames>
        <geometryFileName>""</geometryFileName>
      </Body>
      <Body>
        <name>"Coupler"</name>
        <nodeID>"Coupler"</nodeID>
        <status>""</status>
        <mass>0.546</mass>
        <massUnits>"kg"</massUnits>
        <inertia>2.275e-05,0.0,0.0,0.0,0.0055783000000000004,0.0,0.0,0.0,0.005591949999999999</inertia>
        <inertiaUnits>"kg*m^2"</inertiaUnits>
        <volume>7e-05</volume>
        <volumeUnits>"m^3"</volumeUnits>
        <surfaceArea>0</surfaceArea>
        <surfaceAreaUnits>"m^2"</surfaceAreaUnits>
        <frames>
          <Frame>
            <name>"CG"</name>
            <nodeID>"CG"</nodeID>
            <position>0.20687021306712805,0.16417016411588886,0.02</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>0.8964012175264461,0.44324356421397143,0.0,-0.44324356421397143,0.8964012175264461,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
          <Frame>
            <name>"CS1"</name>
            <nodeID>"CS1"</nodeID>
            <position>0.05000000000000002,0.08660254037844387,0.0</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>1.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
          <Frame ref="6">
            <name>"CS2"</name>
            <nodeID>"CS2"</nodeID>
            <position>0.05000000000000002,0.08660254037844387,0.0</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>1.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
          <Frame ref="7">
            <name>"CS3"</name>
            <nodeID>"CS3"</nodeID>
            <position>0.3637404261342561,0.24173778785333386,0.0</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>1.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
        </frames>
        <geometryFileName>""</geometryFileName>
      </Body>
      <Body>
        <name>"Rocker"</name>
        <nodeID>"Rocker"</nodeID>
        <status>""</status>
        <mass>0.39</mass>
        <massUnits>"kg"</massUnits>
        <inertia>1.6250000000000002e-05,0.0,0.0,0.0,0.0020345000000000003,0.0,0.0,0.0,0.00204425</inertia>
        <inertiaUnits>"kg*m^2"</inertiaUnits>
        <volume>5e-05</volume>
        <volumeUnits>"m^3"</volumeUnits>
        <surfaceArea>0</surfaceArea>
        <surfaceAreaUnits>"m^2"</surfaceAreaUnits>
        <frames>
          <Frame>
            <name>"CG"</name>
            <nodeID>"CG"</nodeID>
            <position>0.33187021306712805,0.12086889392666693,0.01</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>0.25496170453702455,0.9669511514133353,0.0,-0.9669511514133353,0.25496170453702455,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
          <Frame>
            <name>"CS1"</name>
            <nodeID>"CS1"</nodeID>
            <position>0.3,0.0,0.0</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>1.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
          <Frame ref="8">
            <name>"CS2"</name>
            <nodeID>"CS2"</nodeID>
            <position>0.3,0.0,0.0</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>1.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
          <Frame ref="9">
            <name>"CS3"</name>
            <nodeID>"CS3"</nodeID>
            <position>0.3637404261342561,0.24173778785333386,0.0</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>1.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
        </frames>
        <geometryFileName>""</geometryFileName>
      </Body>
    </bodies>
    <joints>
      <SimpleJoint>
        <name>"RootGround--Base"</name>
        <nodeID>"RootGround--Base"</nodeID>
        <status>""</status>
        <base>
          <JointSide>
            <name>""</name>
            <connection>
              <Frame ref="10"></Frame>
            </connection>
          </JointSide>
        </base>
        <follower>
          <JointSide>
            <name>""</name>
            <connection>
              <Frame ref="1"></Frame>
            </connection>
          </JointSide>
        </follower>
        <primitives>
          <Primitive>
            <name>"weld"</name>
            <nodeID>""</nodeID>
            <referenceFrame>"WORLD"</referenceFrame>
            <axis>0,0,1</axis>
          </Primitive>
        </primitives>
      </SimpleJoint>
      <SimpleJoint>
        <name>"Base--Crank"</name>
        <nodeID>"Base--Crank"</nodeID>
        <status>""</status>
        <base>
          <JointSide>
            <name>""</name>
            <connection>
              <Frame ref="2"></Frame>
            </connection>
          </JointSide>
        </base>
        <follower>
          <JointSide>
            <name>""</name>
            <connection>
              <Frame ref="4"></Frame>
            </connection>
          </JointSide>
        </follower>
        <primitives>
          <Primitive>
            <name>"revolute"</name>
            <nodeID>""</nodeID>
            <referenceFrame>"WORLD"</referenceFrame>
            <axis>0,0,1</axis>
          </Primitive>
        </primitives>
      </SimpleJoint>
      <SimpleJoint>
        <name>"Base--Rocker"</name>
        <nodeID>"Base--Rocker"</nodeID>
        <status>""</status>
        <base>
          <JointSide>
            <name>""</name>
            <connection>
              <Frame ref="3"></Frame>
            </connection>
          </JointSide>
        </base>
        <follower>
          <JointSide>
            <name>""</name>
            <connection>
              <Frame ref="8"></Frame>
            </connection>
          </JointSide>
        </follower>
        <primitives>
          <Primitive>
            <name>"revolute"</name>
            <nodeID>""</nodeID>
            <referenceFrame>"WORLD"</referenceFrame>
            <axis>0,0,1</axis>
          </Primitive>
        </primitives>
      </SimpleJoint>
      <SimpleJoint>
        <name>"Crank--Coupler"</name>
        <nodeID>"Crank--Coupler"</nodeID>
        <status>""</status>
        <base>
          <JointSide>
            <name>""</name>
            <connection>
              <Frame ref="5"></Frame>
            </connection>
          </JointSide>
        </base>
        <follower>
          <JointSide>
            <name>""</name>
            <connection>
              <Frame ref="6"></Frame>
            </connection>
          </JointSide>
        </follower>
        <primitives>
          <Primitive>
            <name>"revolute"</name>
            <nodeID>""</nodeID>
            <referenceFrame>"WORLD"</referenceFrame>
            <axis>0,0,1</axis>
          </Primitive>
        </primitives>
      </SimpleJoint>
      <SimpleJoint>
        <name>"Coupler--Rocker"</name>
        <nodeID>"Coupler--Rocker"</nodeID>
        <status>""</status>
        <base>
          <JointSide>
            <name>""</name>
            <connection>
              <Frame ref="7"></Frame>
            </connection>
          </JointSide>
        </base>
        <follower>
          <JointSide>
            <name>""</name>
            <connection>
              <Frame ref="9"></Frame>
            </connection>
          </JointSide>
        </follower>
        <primitives>
          <Primitive>
            <name>"revolute"</name>
            <nodeID>""</nodeID>
            <referenceFrame>"WORLD"</referenceFrame>
            <axis>0,0,1</axis>
          </Primitive>
        </primitives>
      </SimpleJoint>
    </joints>
    <grounds>
      <Ground>
        <name>"RootGround"</name>
        <nodeID>"RootGround"</nodeID>
        <status>""</status>
        <frame>
          <Frame ref="10">
            <name>"CS1"</name>
            <nodeID>"CS1"</nodeID>
            <position>0.0,0.0,0.0</position>
            <positionOrigin>"WORLD"</positionOrigin>
            <positionReferenceFrame>"WORLD"</positionReferenceFrame>
            <positionUnits>"m"</positionUnits>
            <orientation>1.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,1.0</orientation>
            <orientationType>"3x3 Transform"</orientationType>
            <orientationUnits>"rad"</orientationUnits>
            <orientationReferenceFrame>"WORLD"</orientationReferenceFrame>
          </Frame>
        </frame>
      </Ground>
    </grounds>
  </SimMechanics>
</PhysicalModelingXMLFile>
