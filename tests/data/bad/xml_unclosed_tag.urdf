<!-- Broken XML: <link name="arm"> is never closed. Must: FormatError::Xml naming the mismatched tag. -->
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1"/>
    </inertial>
</robot>
