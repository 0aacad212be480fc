dog: dog3
notes: !firdog:1dog: dogg
3notes day sa, :jotes: !





: day !dog: da3
jotes: !


?


: dayèsa, 