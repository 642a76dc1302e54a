<!-- Text and a second root element after </robot>. Must: FormatError::Xml (one root only). -->
<robot name="bad">
  <link name="base"/>
</robot>
<robot name="second"/>
