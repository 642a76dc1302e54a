<!-- A <link> without a name attribute. Must: FormatError::Structure naming the line of the unnamed link. -->
<robot name="bad">
  <link name="base"/>
  <link/>
</robot>
