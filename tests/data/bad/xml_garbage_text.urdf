<!-- Valid UTF-8 garbage inside the document: a stray "<" and "&" are not XML. Must: FormatError::Xml. -->
<robot name="bad">
  <link name="base"/> < & %$#@!
</robot>
