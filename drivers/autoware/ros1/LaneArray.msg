int32 id
Lane[] lanes
