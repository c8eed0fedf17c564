include: [room.yaml, room.yaml]
