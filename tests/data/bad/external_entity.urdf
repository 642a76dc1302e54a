<?xml version="1.0"?>
<!-- An external entity (XXE) pointing at /etc/passwd. Must: a clean FormatError::Xml; the file is never read. -->
<!DOCTYPE robot [
  <!ENTITY xxe SYSTEM "file:///etc/passwd">
]>
<robot name="xxe">
  <link name="&xxe;"/>
</robot>
