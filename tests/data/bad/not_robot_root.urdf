<!-- The root element is <sdf>, not <robot>. Must: FormatError::Structure naming <sdf>. -->
<sdf version="1.6">
  <model name="m"><link name="base"/></model>
</sdf>
