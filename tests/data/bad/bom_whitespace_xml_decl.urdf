  
<?xml version="1.0"?>
<!-- BOM and whitespace BEFORE the XML declaration: XML 1.0 requires the declaration first. Decided: refused, FormatError::Xml. -->
<robot name="bom">
  <link name="base"/>
</robot>
