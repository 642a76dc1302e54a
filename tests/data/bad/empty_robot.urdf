<!-- A <robot> with no links at all. Must: ModelError::Empty. -->
<robot name="bad">

</robot>
