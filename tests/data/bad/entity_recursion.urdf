<?xml version="1.0"?>
<!-- Entities that refer to each other (a -> b -> a). Must: a clean FormatError::Xml, no hang. -->
<!DOCTYPE robot [
  <!ENTITY a "&b;">
  <!ENTITY b "&a;">
]>
<robot name="&a;">
  <link name="base"/>
</robot>
